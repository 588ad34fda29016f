#pragma once
// The live views' tests read a Server-Sent Events body back into its events (tests/app/test_live_server.cpp,
// test_campaign_server.cpp).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace stc::app::test {

/// The events of a stream, in order: (name, data).
inline std::vector<std::pair<std::string, std::string>> events_of(const std::string& body) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 0;
  while ((at = body.find("event: ", at)) != std::string::npos) {
    const std::size_t nl = body.find('\n', at);
    const std::size_t data = body.find("data: ", nl) + 6;
    const std::size_t end = body.find("\n\n", data);
    out.emplace_back(body.substr(at + 7, nl - at - 7), body.substr(data, end - data));
    at = end;
  }
  return out;
}

}  // namespace stc::app::test

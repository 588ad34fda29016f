// The live views' shared server plumbing (app/live/live_http.hpp).
#include "app/live/live_http.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

#include "core/error.hpp"

namespace stc::app {

void serve_read_only_page(httplib::Server& http, const char* page) {
  // Nothing on these servers takes input: refuse a write outright, before any route is looked up.
  http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.method == "GET" || req.method == "HEAD") return httplib::Server::HandlerResponse::Unhandled;
    res.status = 405;
    res.set_header("Allow", "GET, HEAD");
    res.set_content("read-only: only GET\n", "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });
  http.Get("/", [page](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_content(page, "text/html; charset=utf-8");
  });
}

int listen_in_background(httplib::Server& http, const LiveAddress& at, std::thread& thread, const char* what) {
  // httplib's default also sets SO_REUSEPORT, with which a second server on a port in use binds too and the
  // two share its connections; SO_REUSEADDR alone lets a port be reused at once yet refuses one in use.
  http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
  });
  const int port = at.port == 0 ? http.bind_to_any_port(at.host) : (http.bind_to_port(at.host, at.port) ? at.port : -1);
  if (port <= 0)
    throw InputError("live", "cannot listen on " + at.host + ":" + std::to_string(at.port) +
                                 " (in use, or not an address of this machine)");
  if (at.host != "127.0.0.1" && at.host != "localhost")
    std::cerr << what << ": listening on " << at.host << ":" << port
              << ", not only this machine's loopback: anyone who can reach it can watch" << std::endl;
  thread = std::thread([&http] { http.listen_after_bind(); });
  // httplib's stop() does nothing until the listening loop runs, so a server stopped right after it was made
  // (a run that ends at once) would listen for ever and its thread never join: wait for the loop (a few ms).
  for (int i = 0; i < 5000 && !http.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return port;
}

std::string sse_event(const char* name, const std::string& data) {
  return std::string("event: ") + name + "\ndata: " + data + "\n\n";
}

std::string json_line(const Report& r) {
  std::ostringstream os;
  r.print(os, true);
  std::string s = os.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string live_url(const std::string& host, int port) { return "http://" + host + ":" + std::to_string(port) + "/"; }

}  // namespace stc::app

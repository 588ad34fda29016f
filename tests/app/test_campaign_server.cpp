// The campaign live view's server (app/live/campaign_server.hpp) read by an HTTP client: the page, the stream's
// events in order (campaign; a row per finished run, NaN as null; end), every row for a client that connects
// late as for one that was there from the start, and 405 for every method but GET.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "app/live/campaign_server.hpp"
#include "core/error.hpp"
#include "runner/run_metrics_sink.hpp"

// After the project's headers: <resolv.h>, which httplib includes, defines `_res`, a name Eigen uses.
#include <httplib.h>

#include "sse_events.hpp"

namespace stc::app {
namespace {

using test::events_of;

struct Endpoint {
  std::string host;
  int port;
};
Endpoint endpoint(const std::string& url) {  // http://HOST:PORT/
  const std::string hp = url.substr(7, url.size() - 8);
  return {hp.substr(0, hp.find(':')), std::stoi(hp.substr(hp.find(':') + 1))};
}

std::string read_stream(const Endpoint& at) {
  httplib::Client client(at.host, at.port);
  client.set_read_timeout(10, 0);
  std::string body;
  client.Get("/stream", [&body](const char* d, std::size_t n) {
    body.append(d, n);
    return true;
  });
  return body;
}

runner::SweepStart campaign_start() {
  runner::SweepStart s;
  s.campaign_name = "unit";
  s.columns = {"seed", "set.x"};
  for (const auto& m : runner::metric_names()) s.columns.push_back(m);
  s.campaign_runs = 3;
  s.total = 3;
  return s;
}

TEST(CampaignServer, StreamsTheCampaignItsRowsAndTheEndToEarlyAndLateClients) {
  CampaignServer server(parse_live_address("127.0.0.1:0"));
  const Endpoint at = endpoint(server.url());
  std::string early;
  std::thread early_client([&] { early = read_stream(at); });  // connected before anything happened
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const runner::SweepStart s = campaign_start();
  server.start(s);
  for (std::uint64_t i = 0; i < 3; ++i) {
    std::vector<double> values(s.columns.size(), static_cast<double>(i));
    if (i == 1) values[3] = std::nan("");
    server.row({i + 1, 3, 2 - i, "run-" + std::to_string(2 - i), &values, 0.1 * static_cast<double>(i + 1)});
  }
  Report end;
  end.add("ran", 3LL);
  server.finish(end);
  const std::string late = read_stream(at);  // after the end: every event kept
  early_client.join();
  for (const std::string* body : {static_cast<const std::string*>(&early), static_cast<const std::string*>(&late)}) {
    const auto ev = events_of(*body);
    ASSERT_EQ(ev.size(), 5u) << body->substr(0, 400);
    EXPECT_EQ(ev[0].first, "campaign");
    EXPECT_NE(ev[0].second.find("\"name\": \"unit\""), std::string::npos) << ev[0].second;
    EXPECT_NE(ev[0].second.find("\"columns\": [\"seed\", \"set.x\", \"e_rms_truth_in\""), std::string::npos) << ev[0].second;
    EXPECT_NE(ev[0].second.find("\"metrics_from\": 2"), std::string::npos) << ev[0].second;
    for (int k = 1; k <= 3; ++k) EXPECT_EQ(ev[static_cast<std::size_t>(k)].first, "row");
    EXPECT_NE(ev[1].second.find("\"finished\": 1, \"total\": 3, \"index\": 2, \"label\": \"run-2\""), std::string::npos)
        << ev[1].second;
    EXPECT_NE(ev[2].second.find("\"values\": [1, 1, 1, null, 1"), std::string::npos) << ev[2].second;
    EXPECT_EQ(ev[4].first, "end");
    EXPECT_EQ(ev[4].second, "{\"ran\": 3}");
  }
  EXPECT_EQ(server.events(), 5u);
}

TEST(CampaignServer, ServesThePageAndRefusesEveryMethodButGet) {
  CampaignServer server(parse_live_address(":0"));
  const Endpoint at = endpoint(server.url());
  httplib::Client client(at.host, at.port);
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("new EventSource(\"stream\")"), std::string::npos);
  const auto post = client.Post("/stream", "x", "text/plain");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 405);
  EXPECT_EQ(post->get_header_value("Allow"), "GET, HEAD");
  for (const auto& res : {client.Put("/", "x", "text/plain"), client.Delete("/stream"), client.Patch("/", "x", "text/plain")}) {
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 405);
  }
}

TEST(CampaignServer, RefusesAnAddressInUse) {
  CampaignServer first(parse_live_address("127.0.0.1:0"));
  const int port = endpoint(first.url()).port;
  try {
    CampaignServer second(parse_live_address("127.0.0.1:" + std::to_string(port)));
    ADD_FAILURE() << "bound twice";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "live");
  }
}

}  // namespace
}  // namespace stc::app

// The live view's server (app/live/live_server.hpp) read by an HTTP client: the page, then the stream's events in
// order (info; frames, one per 20 ms of run time; stopped; end), each frame carrying its bin's last sample and
// the bin's flags; the --live address parser's refusals; a port in use refused.
#include <gtest/gtest.h>

#include <httplib.h>

#include "sse_events.hpp"

#include <chrono>
#include <string>
#include <vector>

#include "app/live/live_server.hpp"
#include "core/error.hpp"

namespace stc::app {
namespace {

TEST(LiveAddress, ParsesHostAndPortAndRefusesTheRest) {
  EXPECT_EQ(parse_live_address("127.0.0.1:9000").port, 9000);
  EXPECT_EQ(parse_live_address("127.0.0.1:9000").host, "127.0.0.1");
  EXPECT_EQ(parse_live_address(":0").host, "127.0.0.1");
  EXPECT_EQ(parse_live_address("8080").port, 8080);
  EXPECT_EQ(parse_live_address("0.0.0.0:1").host, "0.0.0.0");
  for (const char* bad : {"", ":", "host:", "1:65536", "1:-1", "1:80x", "x"}) {
    try {
      parse_live_address(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.param(), "live") << bad;
    }
  }
}

using test::events_of;

TEST(LiveServer, ServesThePageAndTheEventsInOrder) {
  hal::LiveFeed feed(1000.0);
  Report info;
  info.add("name", std::string("unit"));
  LiveServer server(parse_live_address("127.0.0.1:0"), feed, info);
  const std::string url = server.url();
  const std::string hostport = url.substr(7, url.size() - 8);
  httplib::Client client(hostport.substr(0, hostport.find(':')), std::stoi(hostport.substr(hostport.find(':') + 1)));
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("EventSource(\"stream\")"), std::string::npos);

  hal::Reading reading;
  hal::TickRecord r;
  r.reading = &reading;
  for (std::uint64_t k = 0; k < 100; ++k) {  // 0.1 s at 1 kHz: five 20 ms frames
    r.k = k;
    r.command.phi_cmd_deg = static_cast<double>(k);
    r.loop_flags = k == 23 ? (hal::kLoopOverrun | hal::kLoopSetStart) : hal::kLoopSetStart;
    feed.append(r);
  }
  Report stopped;
  stopped.add("stop_reason", std::string("completed"));
  server.stopped(stopped);
  Report end;
  end.add("exit_code", 0LL);
  server.finish(end);

  std::string body;
  const auto res = client.Get("/stream", [&body](const char* d, std::size_t n) {
    body.append(d, n);
    return true;
  });
  ASSERT_TRUE(res);
  const auto ev = events_of(body);
  ASSERT_EQ(ev.size(), 4u) << body.substr(0, 400);
  EXPECT_EQ(ev[0].first, "info");
  EXPECT_EQ(ev[0].second, "{\"name\": \"unit\"}");
  EXPECT_EQ(ev[1].first, "frames");
  EXPECT_EQ(ev[2].first, "stopped");
  EXPECT_EQ(ev[3].first, "end");
  const std::string& frames = ev[1].second;
  std::size_t n = 0;
  for (std::size_t at = 0; (at = frames.find("\"k\": ", at)) != std::string::npos; ++at) ++n;
  EXPECT_EQ(n, 5u);
  EXPECT_NE(frames.find("\"k\": 19, \"t\": 0.019"), std::string::npos);  // a bin's last sample
  EXPECT_NE(frames.find("\"pc\": 39"), std::string::npos);
  // The overrun at k = 23 is in the second bin (20-39): its flags OR-ed, counted once.
  const std::size_t second = frames.find("\"k\": 39");
  ASSERT_NE(second, std::string::npos);
  const std::string bin2 = frames.substr(second, frames.find('}', second) - second);
  EXPECT_NE(bin2.find("\"lf\": 17"), std::string::npos) << bin2;
  EXPECT_NE(bin2.find("\"ov\": 1"), std::string::npos) << bin2;
}

TEST(LiveServer, RefusesAPortInUse) {
  hal::LiveFeed feed(1000.0);
  LiveServer first(parse_live_address("127.0.0.1:0"), feed, Report{});
  const std::string url = first.url();
  const std::string port = url.substr(url.rfind(':') + 1, url.size() - url.rfind(':') - 2);
  try {
    LiveServer second(parse_live_address("127.0.0.1:" + port), feed, Report{});
    ADD_FAILURE() << "a second server bound port " << port;
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "live");
  }
}

TEST(LiveServer, EndsPromptlyWhenTheEndFollowsTheStopAtOnce) {
  // stopped() then finish() at once, as a run that ends right after its loop does: the end must never be
  // missed (a race once left the stream open and finish() waiting its full 2 s).
  for (int i = 0; i < 40; ++i) {
    hal::LiveFeed feed(1000.0);
    LiveServer server(parse_live_address("127.0.0.1:0"), feed, Report{});
    server.stopped(Report{});
    const auto t0 = std::chrono::steady_clock::now();
    server.finish(Report{});
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0) << "run " << i;
  }
}

}  // namespace
}  // namespace stc::app

#pragma once
// What the live views' servers (app/live/live_server.hpp for a run, app/live/campaign_server.hpp for a
// campaign) share over cpp-httplib: the read-only routes' guard (every method but GET answered 405), the page
// at GET /, binding to the asked address (a line on stderr when it is not the loopback), the listening thread,
// and the Server-Sent Events framing.
#include <httplib.h>

#include <string>
#include <thread>

#include "app/live/live_server.hpp"
#include "app/report.hpp"

namespace stc::app {

/// `GET /` serves `page` (HTML); every method but GET and HEAD is answered 405 with `Allow: GET, HEAD`.
void serve_read_only_page(httplib::Server& http, const char* page);

/// Binds `http` at `at` (port 0: any free one), says on stderr when that is not 127.0.0.1 (`what`, e.g.
/// "live view", names the server), and listens on `thread`, returning once it does. The port bound; an
/// InputError naming `live` when the address cannot be bound.
int listen_in_background(httplib::Server& http, const LiveAddress& at, std::thread& thread, const char* what);

/// One Server-Sent Event: `event: NAME` and its one-line `data`.
std::string sse_event(const char* name, const std::string& data);

/// A report as one line of JSON (an event's data).
std::string json_line(const Report& r);

/// http://HOST:PORT/
std::string live_url(const std::string& host, int port);

}  // namespace stc::app

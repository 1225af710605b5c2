#pragma once
// lost-monitor --http: the web console's server (cpp-httplib). It serves the
// page and a read-only JSON API, and streams events to browsers (SSE):
//
//   WebConsole web(config, source);   // binds and listens; throws std::runtime_error naming ADDR:PORT
//   web.publish("team", json);        // from the monitor's thread, any number of times
//   ~WebConsole();                    // stops the server and drops every client
//
// Paths: GET / (the page), /api/team, /api/trips?since=N, /api/robots/NAME,
// /api/stream; POST /api/event only with a token. Anything else is 404, and
// no path reaches the file system. The Source's functions are called on the
// server's threads: they must guard what they read.
//
// A slow or stalled browser never slows the publisher: each stream client has
// a queue of at most client_queue_bytes, and a client whose queue would
// overflow is dropped (it reconnects, and starts again from a snapshot).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace lost::monitor {

struct WebConfig {
  std::string address = "127.0.0.1";
  int port = 8080;                              // 0: any free port (tests)
  std::string token;                            // empty: POST /api/event is refused (403)
  std::size_t max_clients = 32;                 // stream clients at once; more get 503
  std::size_t client_queue_bytes = 4u << 20;    // a stream client's backlog before it is dropped
};

// --http [ADDR:]PORT: ADDR an IPv4 address (default 127.0.0.1), PORT 0 to
// 65535 (0: any free port). Fills address and port, or says what is wrong.
std::optional<std::string> parse_http_option(const std::string& text, WebConfig& config);
// True for 127.0.0.0/8: only this host reaches the console.
bool is_loopback(const std::string& address);

// Where the answers come from. Every member returns JSON text.
struct WebSource {
  std::function<std::string()> team;                                    // GET /api/team
  std::function<std::string(std::size_t since)> trips;                  // GET /api/trips?since=N
  std::function<std::optional<std::string>(const std::string&)> robot;  // GET /api/robots/NAME; none: 404
  std::function<std::string()> snapshot;                                // a stream's first event
  // POST /api/event {"robot": R, "event": E}: an error message, or none when sent.
  std::function<std::optional<std::string>(const std::string& robot, const std::string& event)> send_event;
};

struct WebCounters {
  std::uint64_t requests = 0, not_found = 0, refused_busy = 0, refused_token = 0, bad_requests = 0;
  std::uint64_t streams_opened = 0, streams_dropped = 0;   // dropped: its queue overflowed
  std::size_t streams_now = 0;
};

class WebConsole {
 public:
  WebConsole(WebConfig config, WebSource source);
  ~WebConsole();
  WebConsole(const WebConsole&) = delete;
  WebConsole& operator=(const WebConsole&) = delete;

  int port() const { return port_; }   // the bound port
  // Queues `event` with `data` (one line of JSON) for every stream client.
  void publish(const std::string& event, const std::string& data);
  WebCounters counters() const;

 private:
  struct Client {
    std::mutex mutex;
    std::condition_variable wake;
    std::string queued;   // SSE text not yet written
    bool closed = false;  // dropped, or the console stops
  };
  void install_routes();
  std::shared_ptr<Client> open_stream();
  void close_stream(const std::shared_ptr<Client>& client);

  WebConfig config_;
  WebSource source_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex clients_mutex_;
  std::list<std::shared_ptr<Client>> clients_;
  WebCounters counters_;   // under clients_mutex_
};

}  // namespace lost::monitor

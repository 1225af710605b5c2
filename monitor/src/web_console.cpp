#include "lost/monitor/web_console.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <arpa/inet.h>

#include <chrono>
#include <stdexcept>

#include "lost/core/events.hpp"
#include "lost/report/web_page.hpp"

namespace lost::monitor {

namespace {
constexpr const char* kJson = "application/json";

void answer(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump(), kJson);
}

// since=N, a count of trips: digits only, at most 9 of them.
std::optional<std::size_t> parse_since(const httplib::Request& req) {
  if (!req.has_param("since")) return 0;
  const std::string v = req.get_param_value("since");
  if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoul(v);
}

std::string sse(const std::string& event, const std::string& data) { return "event: " + event + "\ndata: " + data + "\n\n"; }
}  // namespace

std::optional<std::string> parse_http_option(const std::string& text, WebConfig& config) {
  const auto colon = text.rfind(':');
  const std::string address = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  in_addr parsed{};
  if (::inet_pton(AF_INET, address.c_str(), &parsed) != 1)
    return "--http '" + text + "': ADDR must be an IPv4 address, e.g. 127.0.0.1 or 0.0.0.0";
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535)
    return "--http '" + text + "': PORT must be 0 to 65535";
  config.address = address;
  config.port = std::stoi(port);
  return std::nullopt;
}

bool is_loopback(const std::string& address) { return address.rfind("127.", 0) == 0; }

WebConsole::WebConsole(WebConfig config, WebSource source)
    : config_(std::move(config)), source_(std::move(source)), server_(std::make_unique<httplib::Server>()) {
  // A stream holds its worker for as long as it is open: room for every
  // client allowed, and a few for the page and the API beside them.
  const std::size_t workers = config_.max_clients + 4;
  server_->new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  server_->set_payload_max_length(4096);   // the only body is a POST of one Event
  server_->set_write_timeout(5, 0);        // a stalled browser's write gives up
  server_->set_keep_alive_max_count(100);
  install_routes();
  const bool bound = config_.port == 0 ? (port_ = server_->bind_to_any_port(config_.address)) > 0
                                       : server_->bind_to_port(config_.address, config_.port);
  if (!bound) throw std::runtime_error("--http " + config_.address + ":" + std::to_string(config_.port) +
                                       ": cannot listen there (in use, or not an address of this host)");
  if (config_.port != 0) port_ = config_.port;
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

WebConsole::~WebConsole() {
  {
    std::lock_guard lock(clients_mutex_);
    for (const auto& c : clients_) {
      std::lock_guard client_lock(c->mutex);
      c->closed = true;
      c->wake.notify_all();
    }
  }
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<WebConsole::Client> WebConsole::open_stream() {
  auto client = std::make_shared<Client>();
  // Outside the lock: the source takes its own, which the publisher may hold
  // while it waits for this one.
  client->queued = sse("snapshot", source_.snapshot());
  std::lock_guard lock(clients_mutex_);
  if (clients_.size() >= config_.max_clients) {
    ++counters_.refused_busy;
    return nullptr;
  }
  clients_.push_back(client);
  ++counters_.streams_opened;
  return client;
}

void WebConsole::close_stream(const std::shared_ptr<Client>& client) {
  std::lock_guard lock(clients_mutex_);
  clients_.remove(client);
}

void WebConsole::publish(const std::string& event, const std::string& data) {
  const std::string text = sse(event, data);
  std::lock_guard lock(clients_mutex_);
  for (const auto& c : clients_) {
    std::lock_guard client_lock(c->mutex);
    if (c->closed) continue;
    if (c->queued.size() + text.size() > config_.client_queue_bytes) {
      c->closed = true;   // too slow to follow: its worker ends the response
      c->queued.clear();
      ++counters_.streams_dropped;
    } else {
      c->queued += text;
    }
    c->wake.notify_all();
  }
}

WebCounters WebConsole::counters() const {
  std::lock_guard lock(clients_mutex_);
  WebCounters out = counters_;
  out.streams_now = clients_.size();
  return out;
}

void WebConsole::install_routes() {
  auto& s = *server_;
  const auto count = [this](std::uint64_t WebCounters::* what) {
    std::lock_guard lock(clients_mutex_);
    ++counters_.requests;
    if (what) ++(counters_.*what);
  };
  s.Get("/", [count](const httplib::Request&, httplib::Response& res) {
    count(nullptr);
    const auto page = report::console_page();
    res.set_content(page.data(), page.size(), "text/html; charset=utf-8");
  });
  s.Get("/api/team", [this, count](const httplib::Request&, httplib::Response& res) {
    count(nullptr);
    res.set_content(source_.team(), kJson);
  });
  s.Get("/api/trips", [this, count](const httplib::Request& req, httplib::Response& res) {
    const auto since = parse_since(req);
    if (!since) {
      count(&WebCounters::bad_requests);
      return answer(res, 400, "since: a count of trips (0 to 999999999)");
    }
    count(nullptr);
    res.set_content(source_.trips(*since), kJson);
  });
  s.Get(R"(/api/robots/([^/]+))", [this, count](const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    const auto found = core::is_plain_name(name) ? source_.robot(name) : std::nullopt;
    if (!found) {
      count(&WebCounters::not_found);
      return answer(res, 404, "no robot '" + (core::is_plain_name(name) ? name : std::string("?")) + "' in the team");
    }
    count(nullptr);
    res.set_content(*found, kJson);
  });
  s.Get("/api/stream", [this, count](const httplib::Request&, httplib::Response& res) {
    auto client = open_stream();
    if (!client) {
      count(nullptr);
      return answer(res, 503, "at most " + std::to_string(config_.max_clients) + " streams at once");
    }
    count(nullptr);
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [client](std::size_t, httplib::DataSink& sink) {
          std::string out;
          {
            std::unique_lock lock(client->mutex);
            client->wake.wait_for(lock, std::chrono::seconds(1), [&] { return client->closed || !client->queued.empty(); });
            if (client->closed) return false;
            out.swap(client->queued);
          }
          if (out.empty()) out = ": keep-alive\n\n";   // a broken connection shows at the next write
          return sink.write(out.data(), out.size());
        },
        [this, client](bool) { close_stream(client); });
  });
  s.Post("/api/event", [this, count](const httplib::Request& req, httplib::Response& res) {
    if (config_.token.empty() || !source_.send_event) {
      count(&WebCounters::refused_token);
      return answer(res, 403, "sending Events is off: start lost-monitor with --http-token");
    }
    if (req.get_header_value("Authorization") != "Bearer " + config_.token) {
      count(&WebCounters::refused_token);
      return answer(res, 401, "a bearer token is needed (Authorization: Bearer TOKEN)");
    }
    const auto body = nlohmann::json::parse(req.body, nullptr, false);
    const auto field = [&](const char* key) -> std::string {
      return body.is_object() && body.contains(key) && body[key].is_string() ? body[key].get<std::string>() : "";
    };
    const std::string robot = field("robot"), event = field("event");
    if (!core::is_plain_name(robot) || !core::is_plain_name(event)) {
      count(&WebCounters::bad_requests);
      return answer(res, 400, "body: {\"robot\": NAME, \"event\": NAME}, plain names of 1 to 32 characters");
    }
    count(nullptr);
    if (const auto why = source_.send_event(robot, event)) return answer(res, 409, *why);
    res.set_content(nlohmann::json{{"sent", {{"robot", robot}, {"event", event}}}}.dump(), kJson);
  });
  // Any other path (a handler's own 404 has its body already).
  s.set_error_handler([count](const httplib::Request&, httplib::Response& res) {
    if (res.status != 404 || !res.body.empty()) return;
    count(&WebCounters::not_found);
    res.set_content(nlohmann::json{{"error", "not found"}}.dump(), kJson);
  });
}

}  // namespace lost::monitor

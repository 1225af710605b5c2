// The web console's server over loopback (an ephemeral port; no DDS): paths,
// limits, the stream. Its JSON is tested with lost::report (test_web_api.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "lost/monitor/web_console.hpp"

// Last: a system header it includes defines a macro that Eigen's templates trip on.
#include <httplib.h>

using namespace lost::monitor;
using nlohmann::json;

TEST(WebConsole, ParsesTheHttpOption) {
  WebConfig c;
  EXPECT_FALSE(parse_http_option("8080", c));
  EXPECT_EQ(c.address, "127.0.0.1");
  EXPECT_EQ(c.port, 8080);
  EXPECT_FALSE(parse_http_option("0.0.0.0:9000", c));
  EXPECT_EQ(c.address, "0.0.0.0");
  EXPECT_FALSE(is_loopback(c.address));
  for (const char* bad : {"", "x", "70000", "host:80", "1.2.3:80", "127.0.0.1:-1", "127.0.0.1:"})
    EXPECT_TRUE(parse_http_option(bad, c)) << bad;
}

namespace {
// A console on an ephemeral loopback port, fed by counters instead of a team.
struct ServedConsole {
  int snapshots = 0;
  WebConsole web;
  httplib::Client client;
  explicit ServedConsole(WebConfig config = {})
      : web([&] { config.port = 0; return config; }(), source()), client("127.0.0.1", web.port()) {}
  WebSource source() {
    WebSource s;
    s.team = [] { return std::string(R"({"team":"t"})"); };
    s.trips = [](std::size_t since) { return json{{"since", since}}.dump(); };
    s.robot = [](const std::string& name) -> std::optional<std::string> {
      return name == "ant" ? std::optional<std::string>(R"({"name":"ant"})") : std::nullopt;
    };
    s.snapshot = [this] { return json{{"snapshot", ++snapshots}}.dump(); };
    return s;
  }
};
}  // namespace

TEST(WebConsole, ServesThePageAndTheApiAndNothingElse) {
  ServedConsole c;
  auto page = c.client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas id=\"map\""), std::string::npos);
  EXPECT_EQ(c.client.Get("/api/team")->body, R"({"team":"t"})");
  EXPECT_EQ(c.client.Get("/api/trips?since=7")->body, R"({"since":7})");
  EXPECT_EQ(c.client.Get("/api/trips?since=x")->status, 400);
  EXPECT_EQ(c.client.Get("/api/robots/ant")->status, 200);
  EXPECT_EQ(c.client.Get("/api/robots/eve")->status, 404);
  for (const char* path : {"/etc/passwd", "/../../etc/passwd", "/api", "/index.html", "/api/robots/a/b", "/%2e%2e/x"})
    EXPECT_EQ(c.client.Get(path)->status, 404) << path;
  auto post = c.client.Post("/api/event", R"({"robot":"ant","event":"home"})", "application/json");
  EXPECT_EQ(post->status, 403);   // no token: off
  EXPECT_GE(c.web.counters().not_found, 7u);
}

TEST(WebConsole, EventsNeedTheBearerToken) {
  WebConfig config;
  config.token = "0123456789abcdef";
  std::vector<std::pair<std::string, std::string>> sent;
  WebSource source;
  source.team = source.snapshot = [] { return std::string("{}"); };
  source.trips = [](std::size_t) { return std::string("{}"); };
  source.robot = [](const std::string&) { return std::optional<std::string>(); };
  source.send_event = [&](const std::string& robot, const std::string& event) -> std::optional<std::string> {
    sent.emplace_back(robot, event);
    return std::nullopt;
  };
  config.port = 0;
  WebConsole web(config, source);
  httplib::Client client("127.0.0.1", web.port());
  const std::string body = R"({"robot":"ant","event":"home"})";
  EXPECT_EQ(client.Post("/api/event", body, "application/json")->status, 401);
  EXPECT_EQ(client.Post("/api/event", {{"Authorization", "Bearer wrong"}}, body, "application/json")->status, 401);
  const httplib::Headers ok{{"Authorization", "Bearer 0123456789abcdef"}};
  EXPECT_EQ(client.Post("/api/event", ok, R"({"robot":"a b","event":"home"})", "application/json")->status, 400);
  EXPECT_EQ(client.Post("/api/event", ok, "not json", "application/json")->status, 400);
  EXPECT_EQ(client.Post("/api/event", ok, body, "application/json")->status, 200);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].second, "home");
}

TEST(WebConsole, StreamsASnapshotThenEventsAndRefusesClientsBeyondTheLimit) {
  WebConfig config;
  config.max_clients = 2;
  ServedConsole c(config);
  std::string first;
  std::thread reader([&] {
    httplib::Client client("127.0.0.1", c.web.port());
    client.Get("/api/stream", [&](const char* data, std::size_t n) {
      first.append(data, n);
      return first.find("event: team") == std::string::npos;   // until the published event arrived
    });
  });
  for (int i = 0; i < 50 && c.web.counters().streams_now == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  c.web.publish("team", R"({"n":1})");
  reader.join();
  EXPECT_EQ(first.rfind("event: snapshot\ndata: {\"snapshot\":1}\n\n", 0), 0u) << first;
  EXPECT_NE(first.find("event: team\ndata: {\"n\":1}\n\n"), std::string::npos);

  // A closed stream leaves at its next write (a keep-alive each second).
  for (int i = 0; i < 250 && c.web.counters().streams_now > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(c.web.counters().streams_now, 0u);
  // Two streams held open: a third is refused with 503.
  std::atomic<bool> hold{true};
  std::vector<std::thread> holders;
  for (int i = 0; i < 2; ++i)
    holders.emplace_back([&] {
      httplib::Client client("127.0.0.1", c.web.port());
      client.Get("/api/stream", [&](const char*, std::size_t) { return hold.load(); });
    });
  for (int i = 0; i < 100 && c.web.counters().streams_now < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(c.client.Get("/api/stream")->status, 503);
  EXPECT_EQ(c.web.counters().refused_busy, 1u);
  hold = false;
  c.web.publish("team", "{}");   // wakes the holders, whose receivers now stop
  for (auto& h : holders) h.join();
}

TEST(WebConsole, DropsAStreamThatCannotKeepUp) {
  WebConfig config;
  config.client_queue_bytes = 1000;
  ServedConsole c(config);
  // A client that connects and never reads: its queue fills, and it is dropped.
  httplib::Client stalled("127.0.0.1", c.web.port());
  std::atomic<bool> release{false};
  std::thread reader([&] {
    stalled.Get("/api/stream", [&](const char*, std::size_t) {
      while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      return false;
    });
  });
  for (int i = 0; i < 100 && c.web.counters().streams_now == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // 20 MB: more than loopback's socket buffers hold (a few MB), so the
  // client's worker blocks in a write and its queue passes the limit
  // whichever thread runs first (80 kB fitted in the buffers when the worker
  // kept up, and then no client was dropped).
  const std::string big(100'000, 'x');
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) c.web.publish("map", "\"" + big + "\"");
  const double publish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(publish_s, 1.0);   // never waits for the client: 200 publishes, not 200 writes
  EXPECT_EQ(c.web.counters().streams_dropped, 1u);
  release = true;
  reader.join();
}

// The web console: its JSON against a hand-made team, and its server over
// loopback (an ephemeral port; no DDS): paths, limits, the stream.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "lost/monitor/web_api.hpp"
#include "lost/monitor/web_console.hpp"
#include "lost/report/web_page.hpp"

// Last: a system header it includes defines a macro that Eigen's templates trip on.
#include <httplib.h>

using namespace lost::monitor;
using nlohmann::json;
namespace rep = lost::report;

namespace {
rep::StatusRow status(const std::string& robot, double t, lost::core::Vec2 at, std::vector<lost::core::NamedPlace> places) {
  rep::StatusRow s;
  s.robot = robot;
  s.stamp_s = t;
  s.state = "follow";
  s.goal = "source";
  s.position = at;
  s.places = std::move(places);
  return s;
}

// ant is the reference; bug's frame is ant's turned by 90 degrees: bug's
// (0, 10) is ant's (10, 0). Each has one trip and two crumbs.
struct TwoRobotTeam {
  TeamView view{rep::FrameTracker(lost::core::TrailLimits{}, "ant")};
  TwoRobotTeam() {
    view.on_status(status("ant", 10.0, {5.0, 0.0}, {{"home", {0, 0}}, {"source", {10, 0}}}), 100.0);
    auto bug = status("bug", 10.0, {0.0, 5.0}, {{"home", {0, 0}}, {"source", {0, -10}}});
    bug.hint = rep::StatusRow::Hint{"ant", {0.0, -6.0}, 40.0};
    bug.rejected = 3;
    bug.rejected_by_reason = {{"throttled", 3}};
    view.on_status(bug, 100.0);
    view.on_crumb("ant", 11.0, {1.0, 0.0});
    view.on_crumb("bug", 11.0, {0.0, -2.0});
    view.on_trip({"ant", 0, "home", "source", 0.0, 50.0, 10.0});
    view.on_trip({"bug", 0, "home", "source", 5.0, 60.0, 11.0});
  }
};
const json* robot_in(const json& team, const std::string& name) {
  for (const auto& r : team["robots"])
    if (r["name"] == name) return &r;
  return nullptr;
}
}  // namespace

TEST(WebApi, TeamTableWithFramesPosesAndHintsOnTheReferenceMap) {
  TwoRobotTeam t;
  const json team = team_json(t.view, 101.0, WebOptions{"demo", 50.0}, {{"trail/non_finite", 2}});
  EXPECT_EQ(team["team"], "demo");
  EXPECT_EQ(team["reference"], "ant");
  EXPECT_EQ(team["trips"], 2);
  EXPECT_EQ(team["online"], 2);
  EXPECT_DOUBLE_EQ(team["mean_trip_s"].get<double>(), 52.5);
  EXPECT_NEAR(team["efficiency"].get<double>(), 50.0 / 52.5, 1e-9);
  EXPECT_EQ(team["rejected"]["trail/non_finite"], 2);
  const json* bug = robot_in(team, "bug");
  ASSERT_NE(bug, nullptr);
  EXPECT_NEAR((*bug)["frame"]["rotation_deg"].get<double>(), 90.0, 0.01);
  // bug's (0, 5) is ant's (5, 0); its hint at (0, -6) is ant's (-6, 0)... turned: x' = -y.
  EXPECT_NEAR((*bug)["pose"][0].get<double>(), -5.0, 0.01);
  EXPECT_NEAR((*bug)["pose"][1].get<double>(), 0.0, 0.01);
  EXPECT_NEAR((*bug)["hint"]["at"][0].get<double>(), 6.0, 0.01);
  EXPECT_EQ((*bug)["hint"]["from"], "ant");
  EXPECT_EQ((*bug)["rejected_by_reason"]["throttled"], 3);
  EXPECT_TRUE((*robot_in(team, "ant"))["frame"]["reference"].get<bool>());
  // Offline after offline_after_s without a status.
  const json later = team_json(t.view, 110.0, WebOptions{"demo", 50.0}, {});
  EXPECT_EQ(later["online"], 0);
  EXPECT_FALSE((*robot_in(later, "ant"))["online"].get<bool>());
}

TEST(WebApi, TripsSinceAnIndexAndTheNextOne) {
  TwoRobotTeam t;
  const json all = trips_json(t.view, 0);
  EXPECT_EQ(all["trips"].size(), 2u);
  EXPECT_EQ(all["next"], 2);
  EXPECT_EQ(all["trips"][1]["robot"], "bug");
  const json rest = trips_json(t.view, 1);
  ASSERT_EQ(rest["trips"].size(), 1u);
  EXPECT_EQ(rest["since"], 1);
  EXPECT_EQ(trips_json(t.view, 99)["trips"].size(), 0u);
  EXPECT_EQ(trips_json(t.view, 0, 1)["next"], 1);   // capped: the page asks again from next
}

TEST(WebApi, MapDeltaSendsEachPointOnce) {
  TwoRobotTeam t;
  MapCursor cursor;
  const json first = map_delta_json(t.view, cursor);
  ASSERT_TRUE(first["robots"].contains("bug"));
  EXPECT_EQ(first["robots"]["bug"]["crumbs"].size(), 1u);
  EXPECT_NEAR(first["robots"]["bug"]["crumbs"][0][1].get<double>(), 2.0, 0.01);   // (0, -2) turned by 90 degrees
  EXPECT_TRUE(map_delta_json(t.view, cursor)["robots"].empty());
  t.view.on_crumb("ant", 15.0, {2.0, 0.0});
  const json next = map_delta_json(t.view, cursor);
  ASSERT_EQ(next["robots"].size(), 1u);
  EXPECT_EQ(next["robots"]["ant"]["crumbs"].size(), 1u);
  EXPECT_EQ(map_json(t.view)["robots"]["ant"]["crumbs"].size(), 2u);   // the whole map: both
}

TEST(WebApi, TheMapKeepsOnlyTheWindowAndNoRobotWithoutAFrame) {
  TeamView view{rep::FrameTracker(lost::core::TrailLimits{}, "ant"), MapLimits{100.0, 1000, 5.0, 720}};
  view.on_crumb("ant", 1.0, {1.0, 0.0});   // no frame yet: not on the map
  EXPECT_EQ(view.unplaced_crumbs(), 1u);
  view.on_status(status("ant", 2.0, {0, 0}, {{"home", {0, 0}}, {"source", {10, 0}}}), 0.0);
  for (int i = 0; i < 50; ++i) view.on_crumb("ant", 4.0 * i, {1.0 * i, 0.0});
  const auto& crumbs = view.robots().at("ant").crumbs_on_map;
  EXPECT_GE(crumbs.front().t_s, 196.0 - 100.0);
  EXPECT_EQ(crumbs.size(), 26u);   // t = 96 ... 196
  const auto robot = robot_json(view, "ant", 0.0, {});
  ASSERT_TRUE(robot);
  EXPECT_EQ((*robot)["crumbs_on_map"].size(), 26u);
  EXPECT_FALSE(robot_json(view, "nobody", 0.0, {}));
}

TEST(WebApi, ParsesTheHttpOption) {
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

TEST(WebPage, TheReportInlinesItsDataSafely) {
  const std::string page = rep::report_page(R"({"about":"</script><b>","frames":[]})");
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_NE(page.find(R"(<\/script><b>)"), std::string::npos);
  EXPECT_NE(rep::console_page().find("const LOST_REPORT = /*LOST:DATA*/null;"), std::string::npos);
  // Nothing from the internet: no external script, style sheet, import or font.
  for (const char* fetch : {"<script src", "stylesheet", "@import", "url(", "https:", "href=\"http"})
    EXPECT_EQ(rep::console_page().find(fetch), std::string::npos) << fetch;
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
  const std::string big(400, 'x');
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) c.web.publish("map", "\"" + big + "\"");
  const double publish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(publish_s, 1.0);   // never waits for the client: 200 publishes, not 200 writes
  EXPECT_EQ(c.web.counters().streams_dropped, 1u);
  release = true;
  reader.join();
}

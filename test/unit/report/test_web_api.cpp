// The web console's JSON against a hand-made team, the report page, and the
// run recorder that feeds it (lost-sim's report.html, lost-monitor report --html).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../report_data.hpp"
#include "lost/report/run_recorder.hpp"
#include "lost/report/web_api.hpp"
#include "lost/report/web_page.hpp"

using namespace lost::report;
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
// A 600 s run of ant (the reference) and bug (its frame turned by 90
// degrees, as in TwoRobotTeam): a status of each every 10 s, a crumb of each
// every 4 s, and a trip of ant every 100 s, fed in robot-time order.
struct RecordedRun {
  RunRecorder recorder{RecorderOptions{"ant", 90.0, 600.0, 2}};
  std::size_t crumbs = 0;
  RecordedRun() {
    for (int t = 0; t <= 600; ++t) {
      if (t % 4 == 0) {
        recorder.on_crumb("ant", t, {0.01 * t, 0.0});
        recorder.on_crumb("bug", t, {0.0, -0.01 * t});
        crumbs += 2;
      }
      if (t % 100 == 0 && t > 0) recorder.on_trip({"ant", static_cast<std::uint32_t>(t / 100 - 1), "home", "source", t - 100.0, t * 1.0, 20.0});
      if (t % 10 == 0) {
        recorder.on_status(status("ant", t, {0.01 * t, 0.0}, {{"home", {0, 0}}, {"source", {10, 0}}}));
        recorder.on_status(status("bug", t, {0.0, -0.01 * t}, {{"home", {0, 0}}, {"source", {0, -10}}}));
      }
    }
  }
};
}  // namespace

TEST(RunRecorder, FramesEveryPeriodAndEveryPointOnTheReferenceMap) {
  RecordedRun run;
  EXPECT_DOUBLE_EQ(run.recorder.frame_period_s(), 30.0);
  const json data = lost::test::report_data(run.recorder.page("a hand-made run"));
  EXPECT_EQ(data["about"], "a hand-made run");
  // A frame every 30 s up to 600 s: 20 of them, the last at the run's end.
  ASSERT_EQ(data["frames"].size(), 20u);
  for (std::size_t i = 0; i < data["frames"].size(); ++i)
    EXPECT_DOUBLE_EQ(data["frames"][i]["robot_time_s"].get<double>(), std::min(30.0 * (i + 1), 600.0)) << i;
  EXPECT_EQ(data["frames"][3]["trips"], 1);    // at 120 s: the trip that ended at 100 s
  EXPECT_EQ(data["frames"].back()["trips"], 6);
  EXPECT_NEAR(data["frames"].back()["efficiency"].get<double>(), 90.0 / 100.0, 1e-9);
  ASSERT_EQ(data["trips"].size(), 6u);
  // Crumbs before the first status have no frame yet (t = 0, both robots); the rest are all there.
  EXPECT_EQ(data["crumbs"]["ant"].size() + data["crumbs"]["bug"].size(), run.crumbs - 2);
  // bug's (0, -6) is ant's (6, 0): on the reference's map, bug's trail lies on ant's.
  for (const auto& p : data["crumbs"]["bug"]) {
    EXPECT_NEAR(p[1].get<double>(), 0.01 * p[0].get<double>(), 0.011);
    EXPECT_NEAR(p[2].get<double>(), 0.0, 0.011);
  }
  // One believed pose per status (10 s apart, more than the 5 s pose period).
  EXPECT_EQ(data["poses"]["bug"].size(), 61u);
  EXPECT_EQ(data["window_s"], 720.0);
  EXPECT_TRUE(data["drift"].contains("bug"));
}

TEST(RunRecorder, ALargerTeamGetsFewerFramesNotMore) {
  const auto period = [](double duration_s, std::size_t robots) {
    return RunRecorder(RecorderOptions{"", std::nullopt, duration_s, robots}).frame_period_s();
  };
  EXPECT_DOUBLE_EQ(period(600.0, 4), 30.0);          // short runs: every 30 s
  EXPECT_DOUBLE_EQ(period(3 * 3600.0, 4), 36.0);     // at most 300 frames
  EXPECT_DOUBLE_EQ(period(3 * 3600.0, 100), 36.0);   // 300 frames of 100 rows
  EXPECT_DOUBLE_EQ(period(3 * 3600.0, 1000), 360.0); // at most 30000 rows: 30 frames
  // An empty run still makes a page, with one frame and nothing in it.
  RunRecorder empty(RecorderOptions{});
  const json data = lost::test::report_data(empty.page("nothing"));
  ASSERT_EQ(data["frames"].size(), 1u);
  EXPECT_EQ(data["frames"][0]["trips"], 0);
  EXPECT_TRUE(data["crumbs"].empty());
}

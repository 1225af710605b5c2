#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>

#include <nlohmann/json.hpp>

#include "../report_data.hpp"
#include "../temp_dir.hpp"
#include "lost/monitor/csv.hpp"
#include "lost/monitor/report.hpp"
#include "lost/report/team_view.hpp"
#include "lost/monitor/validate.hpp"

using namespace lost::monitor;
using namespace lost::report;
using lost::test::TempDir;

namespace {
// A hand-made log of two robots: ant makes three trips of 100 s, bug one of
// 200 s; bug's frame is ant's turned by 90 degrees.
struct HandMadeLog {
  TempDir dir;
  HandMadeLog() {
    dir.write("trips.csv", std::string(kTripsHeader) +
                               "\n"
                               "ant,0,home,source,0.0,100.0,100.0,30.00\n"
                               "ant,1,source,home,100.0,200.0,100.0,30.00\n"
                               "bug,0,home,source,50.0,250.0,200.0,45.00\n"
                               "ant,2,home,source,200.0,300.0,100.0,30.00\n");
    dir.write("status.csv", std::string(kStatusHeader) +
                                "\n"
                                "ant,1.0,0.00,navigate,source,home,0.00,0,0.00,0,0,home 0 0;source 10 0\n"
                                "bug,1.0,0.00,navigate,source,home,0.00,0,0.00,0,0,home 0 0;source 0 10\n"
                                "ant,2.0,600.00,navigate,home,source,300.00,3,120.00,150,0,home 0 0;source 10 0\n"
                                "bug,2.0,600.00,navigate,home,source,250.00,1,60.00,150,2,home 0 0;source 0 10\n");
    dir.write("crumbs.csv", std::string(kCrumbsHeader) +
                                "\n"
                                "ant,1.0,4.0,home,4.0,1.000,0.000\n"
                                "ant,1.0,8.0,home,8.0,2.000,0.000\n"
                                "bug,1.0,4.0,home,4.0,0.000,1.000\n"
                                "bug,1.0,4.0,home,oops,0.000,1.000\n");
  }
};
}  // namespace

TEST(Report, TableIAndFiguresFromTheLogsAlone) {
  HandMadeLog log;
  const Report r = build_report(log.dir.path, ReportOptions{125.0, {"home", "source"}, "", {}, "scenario hand-made", {}});
  EXPECT_EQ(r.bad_lines, 1u);   // the crumb with d = oops
  // ant: 3 trips, 120 m over 10 min; bug: 1 trip, 60 m; mean trip (3*100+200)/4 = 125 s: 100% efficient.
  EXPECT_NE(r.table.find("ant             3            120             10.0"), std::string::npos) << r.table;
  EXPECT_NE(r.table.find("bug             1             60             10.0"), std::string::npos) << r.table;
  EXPECT_NE(r.table.find("total           4"), std::string::npos) << r.table;
  EXPECT_NE(r.table.find("efficiency: 100.0%"), std::string::npos) << r.table;
  ASSERT_EQ(r.written.size(), 3u);
  const std::string events = log.dir.read("events.svg"), trails = log.dir.read("trails.svg"),
                    drift = log.dir.read("drift.svg");
  for (const auto* svg : {&events, &trails, &drift}) {
    EXPECT_EQ(svg->rfind("<svg", 0) == 0 || svg->find("<svg") != std::string::npos, true);
    EXPECT_NE(svg->find("</svg>"), std::string::npos);
  }
  EXPECT_NE(events.find(">ant<"), std::string::npos);
  EXPECT_NE(drift.find("against ant"), std::string::npos);
  EXPECT_NE(drift.find("<polyline"), std::string::npos);
}

// The HTML report: the web console's page with the run inlined, every trip of the log in it.
TEST(Report, TheHtmlReportHoldsEveryTripOfTheLog) {
  HandMadeLog log;
  const auto html = log.dir.path / "report.html";
  const Report r = build_report(log.dir.path, ReportOptions{125.0, {"home", "source"}, "", {}, "hand-made", html});
  ASSERT_EQ(r.written.size(), 4u);
  EXPECT_EQ(r.written.back(), html);
  const auto data = lost::test::report_data(log.dir.read("report.html"));
  ASSERT_EQ(data["trips"].size(), 4u);
  std::multiset<std::string> keys;
  for (const auto& t : data["trips"]) keys.insert(t["robot"].get<std::string>() + "#" + std::to_string(t["index"].get<int>()));
  EXPECT_EQ(keys, (std::multiset<std::string>{"ant#0", "ant#1", "ant#2", "bug#0"}));
  // Frames in robot-time order, the last with every trip and ant as the reference.
  ASSERT_GE(data["frames"].size(), 2u);
  EXPECT_EQ(data["frames"].back()["trips"], 4);
  EXPECT_EQ(data["frames"].back()["reference"], "ant");
  for (std::size_t i = 1; i < data["frames"].size(); ++i)
    EXPECT_LE(data["frames"][i - 1]["robot_time_s"].get<double>(), data["frames"][i]["robot_time_s"].get<double>());
  // bug's crumb at (0, 1) in its frame is ant's (1, 0): bug's frame is ant's turned by -90 degrees.
  ASSERT_EQ(data["crumbs"]["bug"].size(), 1u);
  EXPECT_NEAR(data["crumbs"]["bug"][0][1].get<double>(), 1.0, 0.01);
  EXPECT_NEAR(data["crumbs"]["bug"][0][2].get<double>(), 0.0, 0.01);
}

TEST(Report, MissingTripLogIsAnErrorNamingTheFile) {
  TempDir dir;
  try {
    build_report(dir.path, {});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trips.csv"), std::string::npos);
  }
}

TEST(TeamView, FramesAndLivesFromStatuses) {
  HandMadeLog log;
  TeamView view;
  const auto statuses = read_csv(log.dir.path / "status.csv", kStatusHeader);
  for (const auto& rec : statuses.records) view.on_status(*parse_status(rec.fields), 0.0);
  ASSERT_TRUE(view.frames().current("bug"));
  EXPECT_NEAR(view.frames().current("bug")->rotation_deg, -90.0, 1e-9);   // bug's frame onto ant's
  EXPECT_NEAR(view.frames().current("bug")->scale, 1.0, 1e-12);
  // An agent restarted from zero starts a new life; its distance adds up.
  lost::report::StatusRow again = *parse_status(statuses.records.back().fields);
  again.stamp_s = 700.0;
  again.distance_m = 5.0;
  again.trips = 0;
  view.on_status(again, 10.0);
  EXPECT_EQ(view.robots().at("bug").lives, 2u);
  EXPECT_DOUBLE_EQ(view.robots().at("bug").distance_m(), 65.0);
}

// Samples may name any robot: the view holds at most kMaxRobots, and a
// rejection never makes a row of its own.
TEST(TeamView, HoldsABoundedTeamWhateverTheSamplesName) {
  TeamView view;
  for (std::size_t i = 0; i < TeamView::kMaxRobots + 10; ++i) {
    lost::report::TripRow trip{"r" + std::to_string(i), 0, "home", "source", 0.0, 10.0, 1.0};
    view.on_trip(trip);
    view.on_crumb(trip.robot, 1.0, {0.0, 0.0});
  }
  EXPECT_EQ(view.robots().size(), TeamView::kMaxRobots);
  EXPECT_EQ(view.ignored(), 20u);
  EXPECT_EQ(view.trips().size(), TeamView::kMaxRobots);
  view.on_reject("r0");
  view.on_reject("eve");
  EXPECT_EQ(view.robots().at("r0").rejected, 1u);
  EXPECT_EQ(view.robots().count("eve"), 0u);
}

namespace {
// The HandMadeLog's team in a TeamView, as the monitor folds it.
struct ConsoleScene {
  HandMadeLog log;
  TeamView view;
  ConsoleScene() {
    for (const auto& rec : read_csv(log.dir.path / "status.csv", kStatusHeader).records)
      view.on_status(*parse_status(rec.fields), 100.0);
    for (const auto& rec : read_csv(log.dir.path / "trips.csv", kTripsHeader).records) view.on_trip(*parse_trip(rec.fields));
  }
};
std::string without_colour(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\x1b') {
      while (i < s.size() && !std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
      continue;
    }
    out += s[i];
  }
  return out;
}
std::size_t widest_line(const std::string& s) {
  std::size_t widest = 0, start = 0;
  for (std::size_t nl; (nl = s.find('\n', start)) != std::string::npos; start = nl + 1) widest = std::max(widest, nl - start);
  return widest;
}
}  // namespace

TEST(Console, TableShowsTheTeamWithLabels) {
  ConsoleScene scene;
  ConsoleOptions options;
  options.optimal_trip_s = 125.0;
  options.width = 200;
  const auto table = render_console(scene.view, 102.0, options);
  EXPECT_EQ(table.rfind("\x1b[H\x1b[2J", 0), 0u);
  EXPECT_NE(table.find("frames against ant"), std::string::npos) << table;
  for (const char* header :
       {"robot", "state", "goal", "trips", "life/min", "rot/deg", "scale", "rej.agt", "rej.mon", "dist/m", "ev.age/s"})
    EXPECT_NE(table.find(header), std::string::npos) << header << "\n" << table;
  EXPECT_NE(table.find("-90.0    1.000"), std::string::npos) << table;
  EXPECT_NE(table.find("ref      ref"), std::string::npos) << "ant is the reference:\n" << table;
  EXPECT_NE(table.find("trips per hour: h1 4"), std::string::npos) << table;
  EXPECT_NE(table.find("efficiency 100.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("rej.mon: its samples this monitor refused"), std::string::npos) << table;
}

TEST(Console, FitsTheTerminalByDroppingTheLeastNeededColumns) {
  ConsoleScene scene;
  ConsoleOptions options;
  for (const std::size_t width : {80u, 60u}) {
    options.width = width;
    const auto table = without_colour(render_console(scene.view, 102.0, options));
    EXPECT_LE(widest_line(table), width) << table;
    EXPECT_NE(table.find("trips"), std::string::npos) << "robot, state, goal and trips always stay:\n" << table;
  }
  options.width = 80;
  const auto table = render_console(scene.view, 102.0, options);
  EXPECT_EQ(table.find("ev.age/s"), std::string::npos) << "the least needed goes first:\n" << table;
  EXPECT_NE(table.find("rej.mon"), std::string::npos) << "both rejection counts fit 80 columns:\n" << table;
  options.width = 35;
  EXPECT_EQ(render_console(scene.view, 102.0, options).find("life/min"), std::string::npos)
      << render_console(scene.view, 102.0, options);
}

TEST(Console, OfflineAndLostRobotsAreColoured) {
  ConsoleScene scene;
  ConsoleOptions options;
  const auto later = render_console(scene.view, 200.0, options);   // no status for 98 s
  EXPECT_NE(later.find("\x1b[1;31mOFFLINE\x1b[0m"), std::string::npos) << later;
  EXPECT_NE(later.find("robots 0/2 online"), std::string::npos) << later;
  options.colour = false;
  EXPECT_EQ(render_console(scene.view, 200.0, options).find('\x1b', std::string("\x1b[H\x1b[2J").size()), std::string::npos)
      << "no colour: no escapes but the redraw";
  lost::report::StatusRow exploring = *scene.view.robots().at("bug").status;
  exploring.stamp_s += 1.0;
  exploring.state = "explore";
  scene.view.on_status(exploring, 200.0);
  options.colour = true;
  EXPECT_NE(render_console(scene.view, 200.5, options).find("\x1b[33mexplore"), std::string::npos);
}

TEST(Console, NoReferenceYetAndOneLineMode) {
  TeamView empty;
  ConsoleOptions options;
  EXPECT_NE(render_console(empty, 0.0, options).find("no reference yet"), std::string::npos);
  ConsoleScene scene;
  options.ansi = false;
  const auto line = render_console(scene.view, 102.0, options);
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  EXPECT_NE(line.find("robots 2/2 online  trips 4  trips per hour: h1 4"), std::string::npos) << line;
}

TEST(Console, LifeCountsFromTheRobotsOwnStartNotFromWhenTheMonitorHeardIt) {
  TeamView view;
  lost::report::StatusRow s;
  s.robot = "ant";
  s.stamp_s = 1800.0;   // a monitor started half an hour into ant's life
  s.started_s = 0.0;
  view.on_status(s, 0.0);
  s.stamp_s = 1860.0;
  view.on_status(s, 60.0);
  ConsoleOptions options;
  options.width = 200;
  EXPECT_NE(render_console(view, 60.0, options).find("31.0"), std::string::npos) << render_console(view, 60.0, options);
}

TEST(Console, APlaceMovedByAnOutsideEventIsNoted) {
  ConsoleScene scene;
  lost::report::StatusRow bug = *scene.view.robots().at("bug").status;
  bug.stamp_s += 1.0;
  bug.outside_event = "home";
  bug.outside_event_s = bug.stamp_s;
  bug.places[0].location = {3.0, 4.0};   // home was at 0 0
  scene.view.on_status(bug, 101.0);
  ConsoleOptions options;
  options.colour = false;
  const auto table = render_console(scene.view, 111.0, options);
  EXPECT_NE(table.find("bug: its Place home moved 5.0 m by an outside Event, 10 s ago"), std::string::npos) << table;
  // The same Event again in the next status is not a second move.
  bug.stamp_s += 1.0;
  scene.view.on_status(bug, 102.0);
  EXPECT_NEAR(*scene.view.robots().at("bug").outside_move->moved_m, 5.0, 1e-9);
  options.note_for_s = 5.0;
  EXPECT_EQ(render_console(scene.view, 111.0, options).find("outside Event"), std::string::npos) << "the note ages out";
}

TEST(Validate, HostileTripsAndStatusesAreRejectedWithAReason) {
  lost::report::TripRow t{"ant", 0, "home", "source", 0.0, 10.0, 3.0};
  EXPECT_FALSE(check_trip(t));
  auto bad = t;
  bad.robot = "ant,x";
  EXPECT_EQ(check_trip(bad), Invalid::bad_name);
  bad = t;
  bad.end_s = std::nan("");
  EXPECT_EQ(check_trip(bad), Invalid::non_finite);
  bad = t;
  bad.end_s = -1.0;
  EXPECT_EQ(check_trip(bad), Invalid::out_of_range);
  lost::report::StatusRow s;
  s.robot = "ant";
  s.places = {{"home", {0, 0}}, {"home", {1, 1}}};
  EXPECT_EQ(check_status(s, {}), Invalid::duplicate_place);
  s.places = {{"home", {1e300, 0}}};
  EXPECT_EQ(check_status(s, {}), Invalid::out_of_range);
  s.places = {{"home\n", {0, 0}}};
  EXPECT_EQ(check_status(s, {}), Invalid::bad_name);
  s.places.assign(17, {"x", {0, 0}});
  EXPECT_EQ(check_status(s, {}), Invalid::too_many_places);
}

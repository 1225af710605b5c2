#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>
#include <vector>

#include "lost/sim/scenario.hpp"
#include "lost/sim/shortest_path.hpp"

using namespace lost::sim;
namespace fs = std::filesystem;

namespace {
const fs::path kDeploy = LOST_DEPLOY_DIR;

// Writes a scenario next to the office map so relative paths resolve.
struct ScenarioFile {
  fs::path path = fs::temp_directory_path() / ("lost_scn_" + std::to_string(::getpid()) + "_" + unique_name() + ".yaml");
  static std::string unique_name() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string n = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : n)
      if (c == '/') c = '_';
    return n;
  }
  explicit ScenarioFile(const std::string& body) {
    std::ofstream(path) << "map: " << (kDeploy / "maps/office.yaml").string() << "\n" << body;
  }
  ~ScenarioFile() { fs::remove(path); }
};
const char* kPlaces = "places:\n  - {event: home, x: 2.0, y: 2.0}\n  - {event: source, x: 26.0, y: 12.0}\n";
const char* kRobot = "robots:\n  - {name: ant, x: 2.0, y: 2.0}\n";
}  // namespace

TEST(Scenario, OfficeLoadsWithPaperRobotsAndDefaults) {
  auto s = load_scenario(kDeploy / "scenarios/office.yaml");
  ASSERT_TRUE(s) << s.error().code.what();
  ASSERT_EQ(s->robots.size(), 4u);
  EXPECT_EQ(s->robots[0].name, "tanis");
  EXPECT_EQ(s->robots[1].name, "bug");
  EXPECT_LT(s->robots[1].odometry.drift_deg_per_min, 0.0);   // Bug turns the other way
  EXPECT_EQ(s->task, (std::vector<std::string>{"source", "home"}));
  EXPECT_EQ(s->start_event, "home");
  EXPECT_DOUBLE_EQ(s->place("home")->radius, 1.0);
}

TEST(Scenario, OfficeLateIsOfficeWithAntJoiningTwentyMinutesIn) {
  auto office = load_scenario(kDeploy / "scenarios/office.yaml");
  auto late = load_scenario(kDeploy / "scenarios/office_late.yaml");
  ASSERT_TRUE(office && late) << (late ? "" : late.error().code.what());
  ASSERT_EQ(late->robots.size(), office->robots.size());
  for (std::size_t i = 0; i < office->robots.size(); ++i) {
    EXPECT_EQ(late->robots[i].name, office->robots[i].name);
    EXPECT_DOUBLE_EQ(late->robots[i].odometry.drift_deg_per_min, office->robots[i].odometry.drift_deg_per_min);
    EXPECT_DOUBLE_EQ(late->robots[i].start, office->robots[i].name == "ant" ? 1200.0 : office->robots[i].start);
  }
}

TEST(Scenario, OfficeRouteIs31MetresWithTwoCorners) {
  auto s = load_scenario(kDeploy / "scenarios/office.yaml");
  ASSERT_TRUE(s);
  const DistanceField field(s->map);
  auto path = shortest_path(field, s->place("home")->position, s->place("source")->position, 0.25);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length, 31.0, 1.0);
  // Two corners: the heading turns by more than 45 degrees exactly twice.
  int corners = 0;
  double heading = std::atan2(path->waypoints[1].y() - path->waypoints[0].y(), path->waypoints[1].x() - path->waypoints[0].x());
  double since_turn = 0.0;
  for (std::size_t i = 1; i + 1 < path->waypoints.size(); ++i) {
    const auto d = path->waypoints[i + 1] - path->waypoints[i];
    since_turn += std::abs(lost::core::wrap_angle(std::atan2(d.y(), d.x()) - heading));
    heading = std::atan2(d.y(), d.x());
    if (since_turn > lost::core::deg_to_rad(45.0)) {
      ++corners;
      since_turn = 0.0;
    }
  }
  EXPECT_EQ(corners, 2) << "path length " << path->length;
}

TEST(Scenario, TheOptimalTripIsTheSameHoweverItsLegsRun) {
  auto s = load_scenario(kDeploy / "scenarios/office.yaml");
  ASSERT_TRUE(s);
  const DistanceField field(s->map);
  const auto serial = optimal_trip_s(*s, field, 0.25, 0.25);
  ASSERT_TRUE(serial);
  // The legs one after another, in reverse order, and on two threads at once.
  std::vector<std::size_t> order;
  const auto reversed = optimal_trip_s(*s, field, 0.25, 0.25, [&](std::size_t n, const std::function<void(std::size_t)>& f) {
    for (std::size_t i = n; i-- > 0;) {
      order.push_back(i);
      f(i);
    }
  });
  const auto threaded = optimal_trip_s(*s, field, 0.25, 0.25, [](std::size_t n, const std::function<void(std::size_t)>& f) {
    std::vector<std::thread> legs;
    for (std::size_t i = 0; i < n; ++i) legs.emplace_back(f, i);
    for (auto& t : legs) t.join();
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 0}));   // [source, home]: two legs
  ASSERT_TRUE(reversed && threaded);
  EXPECT_EQ(*reversed, *serial);
  EXPECT_EQ(*threaded, *serial);
  // Each leg is the route's length over the speed: about 31 m at 0.25 m/s.
  EXPECT_NEAR(*serial, 31.0 / 0.25, 4.0);
}

TEST(Scenario, DefaultStartEventIsTheTasksLast) {
  ScenarioFile f(std::string(kPlaces) + "task: [source, home]\n" + kRobot);
  auto s = load_scenario(f.path);
  ASSERT_TRUE(s) << s.error().code.what();
  EXPECT_EQ(s->start_event, "home");
  EXPECT_DOUBLE_EQ(s->robots[0].odometry.noise, 0.005);
}

TEST(Scenario, EachRobotMayStartAtItsOwnEventOrKnowingNone) {
  ScenarioFile f(std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: ant, x: 2.0, y: 2.0}\n"
                 "  - {name: bee, x: 3.0, y: 2.0, start_event: source}\n  - {name: cat, x: 4.0, y: 2.0, start_event: ''}\n");
  auto s = load_scenario(f.path);
  ASSERT_TRUE(s) << s.error().code.what();
  EXPECT_EQ(s->robots[0].start_event, "home");   // the scenario's
  EXPECT_EQ(s->robots[1].start_event, "source");
  EXPECT_EQ(s->robots[2].start_event, "");
  ScenarioFile none(std::string(kPlaces) + "task: [source, home]\nstart_event: ''\n" + kRobot);
  auto n = load_scenario(none.path);
  ASSERT_TRUE(n) << n.error().code.what();
  EXPECT_EQ(n->robots[0].start_event, "");
}

TEST(Scenario, CarriesTheTeamsParametersForItsBuilding) {
  ScenarioFile f(std::string(kPlaces) + "task: [source, home]\n" + kRobot +
                 "lost: {decay_s: 480, policy: pessimistic}\ncontroller: {keep_right: 0.3, behind_angle_deg: 90}\n"
                 "reading: {search_s: 50}\ncompass: {window_deg: 5, enabled: false}\n");
  auto s = load_scenario(f.path);
  ASSERT_TRUE(s) << s.error().code.what();
  EXPECT_DOUBLE_EQ(s->lost.decay_s, 480.0);
  EXPECT_EQ(s->lost.policy, lost::core::MergePolicy::pessimistic);
  EXPECT_DOUBLE_EQ(s->lost.crumb_period_s, 4.0);   // not given: the paper's
  EXPECT_DOUBLE_EQ(s->controller.keep_right, 0.3);
  EXPECT_NEAR(s->controller.behind_angle, lost::core::deg_to_rad(90.0), 1e-12);
  EXPECT_DOUBLE_EQ(s->controller.cruise_speed, 0.25);
  EXPECT_DOUBLE_EQ(s->reading.search_s, 50.0);
  EXPECT_FALSE(s->compass.enabled);
  EXPECT_NEAR(s->compass.window_rad, lost::core::deg_to_rad(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(s->compass.gain, lost::core::CompassParams{}.gain);
  auto office = load_scenario(kDeploy / "scenarios/office.yaml");
  ASSERT_TRUE(office);
  EXPECT_DOUBLE_EQ(office->lost.decay_s, lost::core::LostParams{}.decay_s);   // none given: the defaults
}

struct BadScenario {
  const char* name;
  std::string body;
  const char* field;
};

class ScenarioRejects : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioRejects, NamingTheKey) {
  ScenarioFile f(GetParam().body);
  auto s = load_scenario(f.path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code.field, GetParam().field) << s.error().code.what();
  EXPECT_NE(s.error().code.what().find(f.path.string()), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Mistakes, ScenarioRejects,
    ::testing::Values(
        BadScenario{"unknown_top_key", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "speed: 3\n", "speed"},
        BadScenario{"unknown_robot_key", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 2, y: 2, colour: red}\n",
                    "robots[0].colour"},
        BadScenario{"task_without_place", std::string(kPlaces) + "task: [source, dock]\n" + kRobot, "task[1]"},
        BadScenario{"start_not_in_task", std::string(kPlaces) + "task: [source]\nstart_event: home\n" + kRobot, "start_event"},
        BadScenario{"robot_start_not_in_task",
                    std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 2, y: 2, start_event: dock}\n",
                    "robots[0].start_event"},
        BadScenario{"huge_drift", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 2, y: 2, drift_deg_per_min: 1e300}\n",
                    "robots[0].drift_deg_per_min"},
        BadScenario{"robot_name_with_space", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: 'a b', x: 2, y: 2}\n",
                    "robots[0].name"},
        BadScenario{"pose_in_wall", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 0.2, y: 0.2}\n", "robots[0]"},
        BadScenario{"place_in_wall", "places:\n  - {event: home, x: 2.0, y: 2.0}\n  - {event: source, x: 0.1, y: 9}\ntask: [source, home]\n" + std::string(kRobot),
                    "places[1]"},
        BadScenario{"duplicate_robot", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 2, y: 2}\n  - {name: a, x: 3, y: 2}\n",
                    "robots[1].name"},
        BadScenario{"missing_y", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: 2}\n", "robots[0].y"},
        BadScenario{"no_robots", std::string(kPlaces) + "task: [source, home]\n", "robots"},
        BadScenario{"unknown_controller_key", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "controller: {speed: 1}\n",
                    "controller.speed"},
        BadScenario{"decay_out_of_range", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "lost: {decay_s: 0}\n",
                    "lost.decay_s"},
        BadScenario{"reading_word", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "reading: {search_s: ages}\n",
                    "reading.search_s"},
        BadScenario{"compass_gain_above_one", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "compass: {gain: 2}\n",
                    "compass.gain"},
        BadScenario{"compass_unknown_key", std::string(kPlaces) + "task: [source, home]\n" + kRobot + "compass: {north: 0}\n",
                    "compass.north"},
        BadScenario{"bad_number", std::string(kPlaces) + "task: [source, home]\nrobots:\n  - {name: a, x: two, y: 2}\n", "robots[0].x"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) { return std::string(param_info.param.name); });

TEST(Scenario, BadMapIsReportedThroughTheMapKey) {
  const fs::path p = fs::temp_directory_path() / ("lost_scn_badmap_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << "map: nowhere.yaml\n" << kPlaces << "task: [source, home]\n" << kRobot;
  auto s = load_scenario(p);
  fs::remove(p);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code.field, "map");
  EXPECT_NE(s.error().code.what().find("nowhere.yaml"), std::string::npos);
}

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lost/agent/agent_config.hpp"
#include "lost/agent/agent_node.hpp"

using namespace lost::agent;
namespace fs = std::filesystem;

namespace {
// A config file in a folder of its own (agents/NAME.yaml), beside a small
// profiles file (dds/profiles.xml) for the paths that resolve against it.
struct ConfigFile {
  fs::path root, path;
  explicit ConfigFile(const std::string& body) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    root = fs::temp_directory_path() / ("lost_agent_cfg_" + std::to_string(::getpid()) + "_" + name);
    fs::create_directories(root / "agents");
    fs::create_directories(root / "dds");
    std::ofstream(root / "dds" / "profiles.xml")
        << "<dds><profiles><participant profile_name=\"lost_participant\"/>"
           "<participant profile_name=\"ros2_participant\"/><participant profile_name=\"ros2_participant_local\"/>"
           "</profiles></dds>\n";
    path = root / "agents" / (name + ".yaml");
    std::ofstream(path) << body;
  }
  ~ConfigFile() { fs::remove_all(root); }
};
const char* kGood =
    "name: bug\nteam: office-demo\ndomain: 3\n"
    "driver: {kind: sim, scenario: ../scenarios/office.yaml, robot: bug, time_scale: 20, epoch: 0}\n"
    "lost: {crumb_period_s: 4, decay_s: 240, read_radius_m: 1.5, policy: pessimistic}\n"
    "dds: {profiles: ../dds/profiles.xml}\nlog: {level: warn}\n";
}  // namespace

TEST(AgentConfigFile, LoadsEveryKeyResolvingPathsAgainstTheFile) {
  ConfigFile f(kGood);
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->name, "bug");
  EXPECT_EQ(c->team, "office-demo");
  EXPECT_EQ(c->domain, 3);
  EXPECT_DOUBLE_EQ(c->time_scale, 20.0);
  EXPECT_EQ(c->lost.policy, lost::core::MergePolicy::pessimistic);
  EXPECT_EQ(c->scenario, f.path.parent_path() / "../scenarios/office.yaml");
  EXPECT_EQ(c->profiles, f.path.parent_path() / "../dds/profiles.xml");
  EXPECT_EQ(c->log_level, "warn");
}

TEST(AgentConfigFile, ReadsEveryLostParameterAndLeavesTheRestAtTheirDefaults) {
  ConfigFile all(
      "name: bug\ndriver: {scenario: s.yaml}\n"
      "lost: {crumb_period_s: 2, decay_s: 600, read_radius_m: 2.5, min_move_m: 0.5, crumb_per_event: true,\n"
      "       policy: none, reanchor: false, calibrate_drift: false, recalibrate_path: false,\n"
      "       place_mean_visits: 1, drift_from_team: false, explore_by_team_goal: true,\n"
      "       explore_to_team_trail: false, max_drift_deg_per_min: 5, max_trail_crumbs: 5000}\n");
  auto c = load_agent_config(all.path);
  ASSERT_TRUE(c) << c.error().code.what();
  const lost::core::LostParams& l = c->lost;
  EXPECT_DOUBLE_EQ(l.crumb_period_s, 2.0);
  EXPECT_DOUBLE_EQ(l.decay_s, 600.0);
  EXPECT_DOUBLE_EQ(l.read_radius_m, 2.5);
  EXPECT_DOUBLE_EQ(l.min_move_m, 0.5);
  EXPECT_TRUE(l.crumb_per_event);
  EXPECT_EQ(l.policy, lost::core::MergePolicy::none);
  EXPECT_FALSE(l.reanchor);
  EXPECT_FALSE(l.calibrate_drift);
  EXPECT_FALSE(l.recalibrate_path);
  EXPECT_EQ(l.place_mean_visits, 1u);
  EXPECT_FALSE(l.drift_from_team);
  EXPECT_TRUE(l.explore_by_team_goal);
  EXPECT_FALSE(l.explore_to_team_trail);
  EXPECT_DOUBLE_EQ(l.max_drift_deg_per_min, 5.0);
  EXPECT_EQ(l.max_trail_crumbs, 5000u);

  ConfigFile one("name: bug\ndriver: {scenario: s.yaml}\nlost: {explore_to_team_trail: false}\n");
  auto d = load_agent_config(one.path);
  ASSERT_TRUE(d) << d.error().code.what();
  const lost::core::LostParams defaults;
  EXPECT_FALSE(d->lost.explore_to_team_trail);
  EXPECT_EQ(d->lost.place_mean_visits, defaults.place_mean_visits);
  EXPECT_EQ(d->lost.max_trail_crumbs, defaults.max_trail_crumbs);
  EXPECT_DOUBLE_EQ(d->lost.min_move_m, defaults.min_move_m);
  EXPECT_EQ(d->lost.policy, defaults.policy);
  EXPECT_TRUE(d->lost.drift_from_team);
}

TEST(AgentConfigFile, UsesEveryInterfaceUnlessTold) {
  ConfigFile f(kGood);
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_TRUE(c->interfaces.empty());
}

TEST(AgentConfigFile, TakesEventsFromLostCtlAndTheOperatorEnclaveUnlessTold) {
  ConfigFile f(kGood);
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->operators, (std::vector<std::string>{"lost-ctl", "operator"}));
  ConfigFile g("name: bug\ndriver: {scenario: s.yaml}\ndds: {operators: [dock-1]}\n");
  c = load_agent_config(g.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->operators, (std::vector<std::string>{"dock-1"}));
}

TEST(AgentConfigFile, ReadsTheInterfacesByNameOrAddress) {
  ConfigFile f("name: bug\ndriver: {scenario: s.yaml}\ndds: {interfaces: [wlan0, 192.168.1.5]}\n");
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->interfaces, (std::vector<std::string>{"wlan0", "192.168.1.5"}));
}

TEST(AgentConfigFile, ReadsAListOfDiscoveryServers) {
  ConfigFile f("name: bug\ndriver: {scenario: s.yaml}\ndds: {discovery_server: ';10.0.0.6:11812'}\n");
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->discovery_server, ";10.0.0.6:11812");
}

TEST(AgentConfigFile, ReadsControllerReadingAndCompassKeysAndLeavesTheRestAtTheirDefaults) {
  ConfigFile f("name: bug\ndriver: {scenario: s.yaml}\n"
               "controller: {cruise_speed: 0.4, stop_bearing_deg: 90, explore_by_memory: false, keep_right: 0, circling_turns: 0}\n"
               "reading: {search_s: 45, meeting_radius_m: 2, home_in_m: 3, sight_tolerance_m: 0.5, look_ahead_m: 0, open_look_ahead_m: 4}\n"
               "compass: {enabled: false, period_s: 2}\n");
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  const lost::core::ControllerParams dc;
  const lost::core::ReadingParams dr;
  EXPECT_DOUBLE_EQ(c->controller.cruise_speed, 0.4);
  EXPECT_NEAR(c->controller.stop_bearing, lost::core::deg_to_rad(90.0), 1e-12);   // degrees in the file
  EXPECT_FALSE(c->controller.explore_by_memory);
  EXPECT_DOUBLE_EQ(c->controller.keep_right, 0.0);
  EXPECT_DOUBLE_EQ(c->controller.circling_turns, 0.0);
  EXPECT_DOUBLE_EQ(c->controller.max_turn_rate, dc.max_turn_rate);
  EXPECT_DOUBLE_EQ(c->controller.full_speed_bearing, dc.full_speed_bearing);
  EXPECT_DOUBLE_EQ(c->reading.search_s, 45.0);
  EXPECT_DOUBLE_EQ(c->reading.meeting_radius_m, 2.0);
  EXPECT_DOUBLE_EQ(c->reading.home_in_m, 3.0);
  EXPECT_DOUBLE_EQ(c->reading.sight_tolerance_m, 0.5);
  EXPECT_DOUBLE_EQ(c->reading.look_ahead_m, 0.0);
  EXPECT_DOUBLE_EQ(c->reading.open_look_ahead_m, 4.0);
  EXPECT_DOUBLE_EQ(c->reading.look_ahead_chord_m, dr.look_ahead_chord_m);
  EXPECT_DOUBLE_EQ(c->reading.stuck_after_s, dr.stuck_after_s);
  EXPECT_DOUBLE_EQ(c->reading.circle_radius_m, dr.circle_radius_m);
  EXPECT_FALSE(c->compass.enabled);
  EXPECT_DOUBLE_EQ(c->compass.period_s, 2.0);
  EXPECT_DOUBLE_EQ(c->compass.min_wall_m, lost::core::CompassParams{}.min_wall_m);
}

TEST(AgentConfigFile, ReadsEveryRos2DriverKeyAndTheTask) {
  ConfigFile f(
      "name: tanis\ntask: [source1, home, source2, home]\nstart_event: \"\"\n"
      "driver: {kind: ros2, ros_domain: 30, namespace: /fleet/tanis, cmd_vel: base/cmd_vel, stamped: true, odom: odometry,\n"
      "         scan: front/scan, events: dock/event, use_sim_time: true, stale_after_s: 0.25, max_speed_m_s: 0.3,\n"
      "         max_turn_rad_s: 2}\n"
      "dds: {profiles: ../dds/profiles.xml, ros2_participant_profile: ros2_participant_local}\n");
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  EXPECT_EQ(c->driver_kind, "ros2");
  EXPECT_EQ(c->ros2.ros_domain, 30);
  EXPECT_EQ(c->ros2.ns, "/fleet/tanis");
  EXPECT_EQ(c->ros2.cmd_vel, "base/cmd_vel");
  EXPECT_TRUE(c->ros2.stamped);
  EXPECT_EQ(c->ros2.odom, "odometry");
  EXPECT_EQ(c->ros2.scan, "front/scan");
  EXPECT_EQ(c->ros2.events, "dock/event");
  EXPECT_TRUE(c->ros2.use_sim_time);
  EXPECT_DOUBLE_EQ(c->ros2.stale_after_s, 0.25);
  EXPECT_DOUBLE_EQ(c->ros2.max_speed_m_s, 0.3);
  EXPECT_DOUBLE_EQ(c->ros2.max_turn_rad_s, 2.0);
  EXPECT_EQ(c->ros2_participant_profile, "ros2_participant_local");
  ASSERT_TRUE(c->task);
  EXPECT_EQ(*c->task, (std::vector<std::string>{"source1", "home", "source2", "home"}));
  EXPECT_EQ(c->start_event, std::optional<std::string>(""));
  EXPECT_TRUE(c->scenario.empty());   // a ROS 2 base needs no scenario
}

TEST(AgentConfigFile, Ros2DefaultsAreTheDocumentedOnes) {
  ConfigFile f("name: tanis\ndriver: {kind: ros2}\n");
  auto c = load_agent_config(f.path);
  ASSERT_TRUE(c) << c.error().code.what();
  const lost::ros2::Ros2Params d;
  EXPECT_EQ(c->ros2.ros_domain, 0);
  EXPECT_EQ(c->ros2.ns, "");
  EXPECT_EQ(c->ros2.cmd_vel, "cmd_vel");
  EXPECT_FALSE(c->ros2.stamped);
  EXPECT_EQ(c->ros2.odom, "odom");
  EXPECT_EQ(c->ros2.scan, "scan");
  EXPECT_EQ(c->ros2.events, "lost/event");
  EXPECT_FALSE(c->ros2.use_sim_time);
  EXPECT_DOUBLE_EQ(c->ros2.stale_after_s, 0.5);
  EXPECT_DOUBLE_EQ(c->ros2.max_speed_m_s, 0.5);
  EXPECT_DOUBLE_EQ(c->ros2.max_turn_rad_s, 1.5);
  EXPECT_EQ(c->ros2_participant_profile, "ros2_participant");
  EXPECT_FALSE(c->task);
}

TEST(AgentConfigFile, ASecurityEnclaveFollowsTheRobotsNameAndIsCheckedWhenRead) {
  ConfigFile f("name: a\ndriver: {scenario: s.yaml}\ndds: {security: {keystore: keys}}\n");
  auto c = load_agent_config(f.path, Overrides{std::string("bug"), {}, {}, {}});
  ASSERT_FALSE(c) << "no keystore there";
  EXPECT_NE(c.error().code.what().find((f.path.parent_path() / "keys" / "enclaves" / "bug").string() + ": no such enclave"),
            std::string::npos)
      << c.error().code.what();
  // --enclave-dir (systemd's credentials) takes its place, and is checked the same way.
  auto d = load_agent_config(f.path, Overrides{{}, {}, {}, std::filesystem::path("/run/credentials/none")});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().code.what().find("--enclave-dir"), std::string::npos) << d.error().code.what();
  EXPECT_NE(d.error().code.what().find("/run/credentials/none: no such enclave"), std::string::npos) << d.error().code.what();
}

TEST(AgentConfigFile, ATeamIsAPlainName) {
  ConfigFile f("name: a\nteam: 'lab/*'\ndriver: {scenario: s.yaml}\n");
  auto c = load_agent_config(f.path);
  ASSERT_FALSE(c) << "a team name with a wildcard would reach into other partitions";
  EXPECT_NE(c.error().code.what().find("team"), std::string::npos) << c.error().code.what();
}

TEST(AgentConfigFile, FlagsOverrideTheFile) {
  ConfigFile f(kGood);
  auto c = load_agent_config(f.path, Overrides{std::string("ant"), 9, std::string("debug"), {}});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->name, "ant");
  EXPECT_EQ(c->robot, "bug");   // the file names the body
  EXPECT_EQ(c->domain, 9);
  EXPECT_EQ(c->log_level, "debug");
}

struct BadConfig {
  const char* name;
  std::string body;
  const char* field;
};
class AgentConfigRejects : public ::testing::TestWithParam<BadConfig> {};

TEST_P(AgentConfigRejects, NamingTheKey) {
  ConfigFile f(GetParam().body);
  auto c = load_agent_config(f.path);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code.field, GetParam().field) << c.error().code.what();
  EXPECT_NE(c.error().code.what().find(f.path.string()), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Mistakes, AgentConfigRejects,
    ::testing::Values(BadConfig{"no_name", "driver: {scenario: s.yaml}\n", "name"},
                      BadConfig{"unknown_key", std::string(kGood) + "colour: red\n", "colour"},
                      BadConfig{"unknown_lost_key", "name: a\ndriver: {scenario: s.yaml}\nlost: {speed: 3}\n", "lost.speed"},
                      BadConfig{"bad_policy", "name: a\ndriver: {scenario: s.yaml}\nlost: {policy: greedy}\n", "lost.policy"},
                      BadConfig{"bad_domain", "name: a\ndomain: 900\ndriver: {scenario: s.yaml}\n", "domain"},
                      BadConfig{"bad_scale", "name: a\ndriver: {scenario: s.yaml, time_scale: 0}\n", "driver.time_scale"},
                      BadConfig{"bad_kind", "name: a\ndriver: {kind: ros, scenario: s.yaml}\n", "driver.kind"},
                      BadConfig{"no_scenario", "name: a\n", "driver.scenario"},
                      BadConfig{"text_decay", "name: a\ndriver: {scenario: s.yaml}\nlost: {decay_s: long}\n", "lost.decay_s"},
                      BadConfig{"fractional_visits", "name: a\ndriver: {scenario: s.yaml}\nlost: {place_mean_visits: 2.5}\n",
                                "lost.place_mean_visits"},
                      BadConfig{"no_visits", "name: a\ndriver: {scenario: s.yaml}\nlost: {place_mean_visits: 0}\n",
                                "lost.place_mean_visits"},
                      BadConfig{"negative_bound", "name: a\ndriver: {scenario: s.yaml}\nlost: {max_trail_crumbs: -1}\n",
                                "lost.max_trail_crumbs"},
                      BadConfig{"bound_past_the_cell_index", "name: a\ndriver: {scenario: s.yaml}\nlost: {max_trail_crumbs: 8388608}\n",
                                "lost.max_trail_crumbs"},
                      BadConfig{"word_for_bool", "name: a\ndriver: {scenario: s.yaml}\nlost: {explore_to_team_trail: maybe}\n",
                                "lost.explore_to_team_trail"},
                      BadConfig{"zero_drift_bound", "name: a\ndriver: {scenario: s.yaml}\nlost: {max_drift_deg_per_min: 0}\n",
                                "lost.max_drift_deg_per_min"},
                      BadConfig{"interfaces_not_a_list", "name: a\ndriver: {scenario: s.yaml}\ndds: {interfaces: wlan0}\n",
                                "dds.interfaces"},
                      BadConfig{"interface_not_a_name", "name: a\ndriver: {scenario: s.yaml}\ndds: {interfaces: [wlan0, 'eth 0']}\n",
                                "dds.interfaces[1]"},
                      BadConfig{"unknown_controller_key", "name: a\ndriver: {scenario: s.yaml}\ncontroller: {speed: 1}\n",
                                "controller.speed"},
                      BadConfig{"circling_window_zero", "name: a\ndriver: {scenario: s.yaml}\ncontroller: {circling_window_s: 0}\n",
                                "controller.circling_window_s"},
                      BadConfig{"negative_keep_right", "name: a\ndriver: {scenario: s.yaml}\ncontroller: {keep_right: -1}\n",
                                "controller.keep_right"},
                      BadConfig{"stop_before_full_speed",
                                "name: a\ndriver: {scenario: s.yaml}\ncontroller: {full_speed_bearing_deg: 40, stop_bearing_deg: 30}\n",
                                "controller.stop_bearing_deg"},
                      BadConfig{"word_for_reading", "name: a\ndriver: {scenario: s.yaml}\nreading: {search_s: long}\n",
                                "reading.search_s"},
                      BadConfig{"sight_a_word", "name: a\ndriver: {scenario: s.yaml}\nreading: {sight_tolerance_m: far}\n",
                                "reading.sight_tolerance_m"},
                      BadConfig{"look_ahead_too_far", "name: a\ndriver: {scenario: s.yaml}\nreading: {look_ahead_m: 50}\n",
                                "reading.look_ahead_m"},
                      BadConfig{"negative_circle", "name: a\ndriver: {scenario: s.yaml}\nreading: {circle_radius_m: -1}\n",
                                "reading.circle_radius_m"},
                      BadConfig{"ros2_sim_key", "name: a\ndriver: {kind: ros2, scenario: s.yaml}\n", "driver.scenario"},
                      BadConfig{"ros2_namespace", "name: a\ndriver: {kind: ros2, namespace: tanis}\n", "driver.namespace"},
                      BadConfig{"ros2_topic", "name: a\ndriver: {kind: ros2, cmd_vel: /cmd_vel}\n", "driver.cmd_vel"},
                      BadConfig{"ros2_domain", "name: a\ndriver: {kind: ros2, ros_domain: 1.5}\n", "driver.ros_domain"},
                      BadConfig{"ros2_stale", "name: a\ndriver: {kind: ros2, stale_after_s: 0}\n", "driver.stale_after_s"},
                      BadConfig{"ros2_speed", "name: a\ndriver: {kind: ros2, max_speed_m_s: fast}\n", "driver.max_speed_m_s"},
                      BadConfig{"ros2_stamped", "name: a\ndriver: {kind: ros2, stamped: sometimes}\n", "driver.stamped"},
                      BadConfig{"sim_ros2_key", "name: a\ndriver: {scenario: s.yaml, use_sim_time: true}\n", "driver.use_sim_time"},
                      BadConfig{"empty_task", "name: a\ntask: []\ndriver: {kind: ros2}\n", "task"},
                      BadConfig{"task_not_names", "name: a\ntask: [home, 'x y']\ndriver: {kind: ros2}\n", "task[1]"},
                      BadConfig{"start_not_in_task", "name: a\ntask: [home, source]\nstart_event: dock\ndriver: {kind: ros2}\n",
                                "start_event"},
                      BadConfig{"missing_profiles", "name: a\ndriver: {scenario: s.yaml}\ndds: {profiles: nope.xml}\n",
                                "dds.profiles"},
                      BadConfig{"misspelt_profile",
                                "name: a\ndriver: {scenario: s.yaml}\ndds: {profiles: ../dds/profiles.xml, participant_profile: lost_partcipant}\n",
                                "dds.participant_profile"},
                      BadConfig{"misspelt_ros2_profile",
                                "name: a\ndriver: {kind: ros2}\ndds: {profiles: ../dds/profiles.xml, ros2_participant_profile: ros_participant}\n",
                                "dds.ros2_participant_profile"},
                      BadConfig{"compass_window_a_word", "name: a\ndriver: {scenario: s.yaml}\ncompass: {window_deg: wide}\n",
                                "compass.window_deg"},
                      BadConfig{"compass_window_a_half_turn", "name: a\ndriver: {scenario: s.yaml}\ncompass: {window_deg: 180}\n",
                                "compass.window_deg"},
                      BadConfig{"reading_not_a_map", "name: a\ndriver: {scenario: s.yaml}\nreading: 3\n", "reading"},
                      BadConfig{"server_without_port", "name: a\ndriver: {scenario: s.yaml}\ndds: {discovery_server: 10.0.0.5}\n",
                                "dds.discovery_server"},
                      BadConfig{"second_server_a_name",
                                "name: a\ndriver: {scenario: s.yaml}\ndds: {discovery_server: '10.0.0.5:11811;ds.local:11811'}\n",
                                "dds.discovery_server"},
                      BadConfig{"interface_a_map", "name: a\ndriver: {scenario: s.yaml}\ndds: {interfaces: [{name: wlan0}]}\n",
                                "dds.interfaces[0]"},
                      BadConfig{"security_without_keystore", "name: a\ndriver: {scenario: s.yaml}\ndds: {security: {enclave: a}}\n",
                                "dds.security.keystore"},
                      BadConfig{"security_unknown_key",
                                "name: a\ndriver: {scenario: s.yaml}\ndds: {security: {keystore: k, key: a.pem}}\n",
                                "dds.security.key"},
                      BadConfig{"security_bad_enclave",
                                "name: a\ndriver: {scenario: s.yaml}\ndds: {security: {keystore: k, enclave: 'a b'}}\n",
                                "dds.security.enclave"},
                      BadConfig{"security_no_enclave", "name: a\ndriver: {scenario: s.yaml}\ndds: {security: {keystore: keys}}\n",
                                "dds.security"},
                      BadConfig{"operator_not_a_name", "name: a\ndriver: {scenario: s.yaml}\ndds: {operators: [ctl, 'a b']}\n",
                                "dds.operators[1]"},
                      BadConfig{"key_not_a_name", "name: a\ndriver: {scenario: s.yaml}\ndds: {[]: 1}\n", "dds"}),
    [](const ::testing::TestParamInfo<BadConfig>& param_info) { return std::string(param_info.param.name); });

TEST(SenderThrottle, AdmitsABurstThenTheRatePerSender) {
  SenderThrottle t(2.0, 5.0, 3);
  int admitted = 0;
  for (int i = 0; i < 20; ++i) admitted += t.admit("mallory", 10.0);
  EXPECT_EQ(admitted, 5);                 // the burst
  EXPECT_TRUE(t.admit("ant", 10.0));      // others are not held back
  EXPECT_FALSE(t.admit("mallory", 10.1)); // 0.2 tokens
  EXPECT_TRUE(t.admit("mallory", 10.6));  // 1.2 tokens
  EXPECT_TRUE(t.admit("bug", 10.6));
  EXPECT_FALSE(t.admit("eve", 10.6));     // a fourth invented sender: beyond max_senders
}

TEST(BoundedQueue, DropsTheOldestWhenFullAndCounts) {
  BoundedQueue<int> q(3);
  for (int i = 0; i < 5; ++i) q.push(i);
  EXPECT_EQ(q.drain(), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_TRUE(q.drain().empty());
}

// Proof that the ROS 2 driver's wire types are ROS 2's, not merely
// consistent with themselves: every message is exchanged, both ways, with a
// peer built on a second DDS implementation, Eclipse Cyclone DDS, whose types
// come from its own IDL compiler and its own IDL (cyclone/ros2_msgs.idl,
// written from the ROS .msg files). Each side fills every field with the
// canonical values of cyclone/canonical.h and checks the other's field by field.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <thread>

#include "cyclone/canonical.h"
#include "lost/ros2/builtin_interfacesPubSubTypes.h"
#include "lost/ros2/geometry_msgsPubSubTypes.h"
#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/ros2_node.hpp"
#include "lost/ros2/rosgraph_msgsPubSubTypes.h"
#include "lost/ros2/sensor_msgsPubSubTypes.h"
#include "lost/ros2/std_msgsPubSubTypes.h"

extern char** environ;

namespace {
namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;
constexpr int kDomain = 80;

void fill(bi::Time_& t, int k) { t.sec(CANON_SEC(k)); t.nanosec(CANON_NANOSEC(k)); }
bool check(const bi::Time_& t, int k) { return t.sec() == CANON_SEC(k) && t.nanosec() == CANON_NANOSEC(k); }
void fill(stdm::Header_& h, int k) { fill(h.stamp(), k); h.frame_id("f" + std::to_string(k)); }
bool check(const stdm::Header_& h, int k) { return check(h.stamp(), k) && h.frame_id() == "f" + std::to_string(k); }
void fill(stdm::String_& s, int k) { s.data("home-" + std::to_string(k)); }
bool check(const stdm::String_& s, int k) { return s.data() == "home-" + std::to_string(k); }
void fill(gm::Vector3_& v, int k) { v.x(CANON_V3_X(k)); v.y(CANON_V3_Y(k)); v.z(CANON_V3_Z(k)); }
bool check(const gm::Vector3_& v, int k) { return v.x() == CANON_V3_X(k) && v.y() == CANON_V3_Y(k) && v.z() == CANON_V3_Z(k); }
void fill(gm::Point_& p, int k) { p.x(CANON_PT_X(k)); p.y(CANON_PT_Y(k)); p.z(CANON_PT_Z(k)); }
bool check(const gm::Point_& p, int k) { return p.x() == CANON_PT_X(k) && p.y() == CANON_PT_Y(k) && p.z() == CANON_PT_Z(k); }
void fill(gm::Quaternion_& q, int k) { q.x(CANON_Q_X(k)); q.y(CANON_Q_Y(k)); q.z(CANON_Q_Z(k)); q.w(CANON_Q_W(k)); }
bool check(const gm::Quaternion_& q, int k) {
  return q.x() == CANON_Q_X(k) && q.y() == CANON_Q_Y(k) && q.z() == CANON_Q_Z(k) && q.w() == CANON_Q_W(k);
}
void fill(gm::Pose_& p, int k) { fill(p.position(), k + 1); fill(p.orientation(), k + 2); }
bool check(const gm::Pose_& p, int k) { return check(p.position(), k + 1) && check(p.orientation(), k + 2); }
void fill(gm::PoseStamped_& p, int k) { fill(p.header(), k + 3); fill(p.pose(), k + 4); }
bool check(const gm::PoseStamped_& p, int k) { return check(p.header(), k + 3) && check(p.pose(), k + 4); }
void fill(gm::PoseWithCovariance_& p, int k) {
  fill(p.pose(), k + 5);
  for (int i = 0; i < 36; ++i) p.covariance()[static_cast<std::size_t>(i)] = CANON_POSE_COV(k, i);
}
bool check(const gm::PoseWithCovariance_& p, int k) {
  for (int i = 0; i < 36; ++i)
    if (p.covariance()[static_cast<std::size_t>(i)] != CANON_POSE_COV(k, i)) return false;
  return check(p.pose(), k + 5);
}
void fill(gm::Twist_& t, int k) { fill(t.linear(), k + 6); fill(t.angular(), k + 7); }
bool check(const gm::Twist_& t, int k) { return check(t.linear(), k + 6) && check(t.angular(), k + 7); }
void fill(gm::TwistStamped_& t, int k) { fill(t.header(), k + 8); fill(t.twist(), k + 9); }
bool check(const gm::TwistStamped_& t, int k) { return check(t.header(), k + 8) && check(t.twist(), k + 9); }
void fill(gm::TwistWithCovariance_& t, int k) {
  fill(t.twist(), k + 10);
  for (int i = 0; i < 36; ++i) t.covariance()[static_cast<std::size_t>(i)] = CANON_TWIST_COV(k, i);
}
bool check(const gm::TwistWithCovariance_& t, int k) {
  for (int i = 0; i < 36; ++i)
    if (t.covariance()[static_cast<std::size_t>(i)] != CANON_TWIST_COV(k, i)) return false;
  return check(t.twist(), k + 10);
}
void fill(nm::Odometry_& o, int k) {
  fill(o.header(), k + 11);
  o.child_frame_id("c" + std::to_string(k));
  fill(o.pose(), k + 12);
  fill(o.twist(), k + 13);
}
bool check(const nm::Odometry_& o, int k) {
  return check(o.header(), k + 11) && o.child_frame_id() == "c" + std::to_string(k) && check(o.pose(), k + 12) &&
         check(o.twist(), k + 13);
}
void fill(nm::Path_& p, int k) {
  fill(p.header(), k + 14);
  p.poses().resize(CANON_PATH_POSES);
  for (int j = 0; j < CANON_PATH_POSES; ++j) fill(p.poses()[static_cast<std::size_t>(j)], k + 15 + j);
}
bool check(const nm::Path_& p, int k) {
  if (!check(p.header(), k + 14) || p.poses().size() != CANON_PATH_POSES) return false;
  for (int j = 0; j < CANON_PATH_POSES; ++j)
    if (!check(p.poses()[static_cast<std::size_t>(j)], k + 15 + j)) return false;
  return true;
}
void fill(sm::LaserScan_& s, int k) {
  fill(s.header(), k + 16);
  s.angle_min(CANON_SCAN_ANGLE_MIN(k));
  s.angle_max(CANON_SCAN_ANGLE_MAX(k));
  s.angle_increment(CANON_SCAN_INCREMENT(k));
  s.time_increment(CANON_SCAN_TIME_INCREMENT(k));
  s.scan_time(CANON_SCAN_TIME(k));
  s.range_min(CANON_SCAN_RANGE_MIN(k));
  s.range_max(CANON_SCAN_RANGE_MAX(k));
  s.ranges().clear();
  for (int j = 0; j < CANON_RANGES; ++j) s.ranges().push_back(CANON_RANGE(k, j));
  s.intensities().clear();
  for (int j = 0; j < CANON_INTENSITIES; ++j) s.intensities().push_back(CANON_INTENSITY(k, j));
}
bool check(const sm::LaserScan_& s, int k) {
  if (!check(s.header(), k + 16) || s.angle_min() != CANON_SCAN_ANGLE_MIN(k) || s.angle_max() != CANON_SCAN_ANGLE_MAX(k) ||
      s.angle_increment() != CANON_SCAN_INCREMENT(k) || s.time_increment() != CANON_SCAN_TIME_INCREMENT(k) ||
      s.scan_time() != CANON_SCAN_TIME(k) || s.range_min() != CANON_SCAN_RANGE_MIN(k) || s.range_max() != CANON_SCAN_RANGE_MAX(k) ||
      s.ranges().size() != CANON_RANGES || s.intensities().size() != CANON_INTENSITIES)
    return false;
  for (int j = 0; j < CANON_RANGES; ++j)
    if (s.ranges()[static_cast<std::size_t>(j)] != CANON_RANGE(k, j)) return false;
  for (int j = 0; j < CANON_INTENSITIES; ++j)
    if (s.intensities()[static_cast<std::size_t>(j)] != CANON_INTENSITY(k, j)) return false;
  return true;
}
void fill(rosgraph_msgs::msg::dds_::Clock_& c, int k) { fill(c.clock(), k + 17); }
bool check(const rosgraph_msgs::msg::dds_::Clock_& c, int k) { return check(c.clock(), k + 17); }

// One message both ways: its writer to Cyclone, its reader from Cyclone, and what arrived.
struct Exchange {
  std::string name;
  std::function<void()> write;
  std::function<int()> take;   // 0 nothing, 1 right, -1 wrong
  int verdict = 0;
};

template <class T, class PubSub>
Exchange exchange(lost::ros2::Ros2Node& node, const std::string& name, int index) {
  auto* writer = node.add_writer("rt/interop/to_cyclone/" + name, new PubSub(), "ros2_event_writer");
  auto* reader = node.add_reader("rt/interop/to_fast/" + name, new PubSub(), "ros2_event_reader");
  Exchange e;
  e.name = name;
  e.write = [writer, index] {
    T sample;
    fill(sample, 100 * index);
    lost::ros2::Ros2Node::write(writer, sample);
  };
  e.take = [reader, index] {
    T sample;
    if (!lost::ros2::Ros2Node::take(reader, sample)) return 0;
    return check(sample, 100 * index + 50) ? 1 : -1;
  };
  return e;
}

// The Cyclone peer as a child process on loopback only; killed if still running at the end.
struct CyclonePeer {
  pid_t pid = -1;
  int status = -1;
  CyclonePeer() {
    setenv("CYCLONEDDS_URI",
           "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
           "<AllowMulticast>false</AllowMulticast></General><Discovery><Peers><Peer address=\"127.0.0.1\"/></Peers>"
           "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex></Discovery>"
           "</Domain></CycloneDDS>",
           1);
    const std::string domain = std::to_string(kDomain);
    char* argv[] = {const_cast<char*>(LOST_CYCLONE_PEER), const_cast<char*>(domain.c_str()), const_cast<char*>("60"), nullptr};
    if (posix_spawn(&pid, LOST_CYCLONE_PEER, nullptr, nullptr, argv, environ) != 0) pid = -1;
  }
  bool exited() {
    if (pid < 0) return true;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      pid = -1;
      return true;
    }
    return false;
  }
  ~CyclonePeer() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
  }
};
}  // namespace

TEST(Ros2Interop, EveryMessageCrossesToCycloneDdsAndBackFieldByField) {
  lost::ros2::Ros2Node node(lost::ros2::NodeConfig{kDomain, LOST_DDS_PROFILES, "ros2_participant_local", "interop"});
  // The order is the seed's index, as in cyclone_peer.c.
  std::vector<Exchange> all;
  all.push_back(exchange<bi::Time_, bi::Time_PubSubType>(node, "Time", 0));
  all.push_back(exchange<stdm::Header_, stdm::Header_PubSubType>(node, "Header", 1));
  all.push_back(exchange<stdm::String_, stdm::String_PubSubType>(node, "String", 2));
  all.push_back(exchange<gm::Vector3_, gm::Vector3_PubSubType>(node, "Vector3", 3));
  all.push_back(exchange<gm::Point_, gm::Point_PubSubType>(node, "Point", 4));
  all.push_back(exchange<gm::Quaternion_, gm::Quaternion_PubSubType>(node, "Quaternion", 5));
  all.push_back(exchange<gm::Pose_, gm::Pose_PubSubType>(node, "Pose", 6));
  all.push_back(exchange<gm::PoseStamped_, gm::PoseStamped_PubSubType>(node, "PoseStamped", 7));
  all.push_back(exchange<gm::PoseWithCovariance_, gm::PoseWithCovariance_PubSubType>(node, "PoseWithCovariance", 8));
  all.push_back(exchange<gm::Twist_, gm::Twist_PubSubType>(node, "Twist", 9));
  all.push_back(exchange<gm::TwistStamped_, gm::TwistStamped_PubSubType>(node, "TwistStamped", 10));
  all.push_back(exchange<gm::TwistWithCovariance_, gm::TwistWithCovariance_PubSubType>(node, "TwistWithCovariance", 11));
  all.push_back(exchange<nm::Odometry_, nm::Odometry_PubSubType>(node, "Odometry", 12));
  all.push_back(exchange<nm::Path_, nm::Path_PubSubType>(node, "Path", 13));
  all.push_back(exchange<sm::LaserScan_, sm::LaserScan_PubSubType>(node, "LaserScan", 14));
  all.push_back(exchange<rosgraph_msgs::msg::dds_::Clock_, rosgraph_msgs::msg::dds_::Clock_PubSubType>(node, "Clock", 15));
  ASSERT_EQ(all.size(), static_cast<std::size_t>(CANON_TYPES));

  CyclonePeer peer;
  ASSERT_GT(peer.pid, 0) << "cannot start " << LOST_CYCLONE_PEER;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!peer.exited() && std::chrono::steady_clock::now() < until) {
    for (Exchange& e : all) {
      e.write();
      if (e.verdict == 0) e.verdict = e.take();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (Exchange& e : all) {   // what arrived in the peer's last moments
    if (e.verdict == 0) e.verdict = e.take();
    EXPECT_EQ(e.verdict, 1) << e.name << (e.verdict == 0 ? " never arrived from Cyclone DDS" : " arrived from Cyclone DDS wrong");
  }
  ASSERT_FALSE(peer.pid > 0) << "the Cyclone peer did not finish within 60 s";
  ASSERT_TRUE(WIFEXITED(peer.status)) << "the Cyclone peer died";
  EXPECT_EQ(WEXITSTATUS(peer.status), 0) << "Cyclone DDS did not receive every message right (its lines are in the test's output)";
}

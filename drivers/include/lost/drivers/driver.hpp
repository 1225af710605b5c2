#pragma once
// What a robot body gives its agent and takes from it. An agent's controller
// sees only this: it never knows whether the body is simulated.
//
// Lifecycle and call order:
//   configure()    once: check settings, open devices. Fails with a message.
//   activate()     once, after configure(): motors and sensors live, the clock runs.
//   step, once per control period, after activate(), in two calls:
//     read()       what the body sensed in the period that just ended: the
//                  odometry increment, the latest laser scan, task Events, and
//                  the body's clock;
//     write(cmd, goal)  the command for the coming period, computed from that reading.
//   deactivate()   once: stops the motors (zero command) and releases devices.
// read() outside activate()..deactivate() returns an empty reading, and write() does nothing.
// time(), health() and show() may be called at any time after configure().
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lost/core/controller.hpp"
#include "lost/core/expected.hpp"
#include "lost/core/odometry.hpp"

namespace lost::drivers {

// A laser scan as a body delivers it: start angle, increment, ranges.
struct LaserScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 8.0;
  std::vector<float> ranges;
  core::ScanView view() const { return {angle_min, angle_increment, range_max, ranges}; }
};

struct BodyReading {
  double time = 0.0;                  // the body's clock (s)
  core::WheelIncrement odometry{};    // since the previous step
  const LaserScan* scan = nullptr;    // valid until the next step
  std::vector<std::string> events;    // "resource given/taken" and the like, since the previous step
};

// Whether the body moves as commanded, and the faults it counted in its inputs.
struct BodyHealth {
  std::string stop_reason;   // empty: moving as commanded; else why it holds the base still (a safety stop)
  std::vector<std::pair<std::string, std::uint64_t>> faults;   // by name, e.g. {"odom_jump", 2}
};

// What the agent believes, for a body that can show it (to RViz, say).
struct MindView {
  core::Pose2 pose;                    // believed pose, in the agent's own frame
  std::optional<core::Vec2> hint;      // the point it steers for
  std::vector<core::Vec2> trail;       // the trail toward its goal, nearest crumb first
};

enum class DriverError { bad_config, device, lifecycle };

struct DriverFailure {
  DriverError code;
  std::string message;
};

class Driver {
 public:
  virtual ~Driver() = default;
  virtual std::optional<DriverFailure> configure() = 0;
  virtual std::optional<DriverFailure> activate() = 0;
  virtual BodyReading read() = 0;
  // `goal` is the Event the robot seeks: a body whose Events come from its
  // surroundings (the experimenter, a dock) may use it; others ignore it.
  virtual void write(const core::VelocityCommand& command, std::string_view goal) = 0;
  virtual void deactivate() = 0;
  // An Event from outside the body (an operator, a dock sensor on the network),
  // delivered with the next step's reading.
  virtual void inject_event(std::string event) = 0;
  // The body's clock now (s); thread-safe. Steps are paced on it.
  virtual double time() const = 0;
  virtual BodyHealth health() const { return {}; }
  virtual void show(const MindView&) {}
};

}  // namespace lost::drivers

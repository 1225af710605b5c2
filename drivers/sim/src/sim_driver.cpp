#include "lost/sim/sim_driver.hpp"

namespace lost::sim {

std::optional<drivers::DriverFailure> SimDriver::configure() {
  if (phase_ != Phase::created) return drivers::DriverFailure{drivers::DriverError::lifecycle, "configure() called twice"};
  if (body_ >= world_.body_count()) return drivers::DriverFailure{drivers::DriverError::bad_config, "no such body"};
  scan_.angle_min = world_.laser_angle_min();
  scan_.angle_increment = world_.laser_increment();
  scan_.range_max = world_.laser_params().range_max;
  phase_ = Phase::configured;
  return std::nullopt;
}

std::optional<drivers::DriverFailure> SimDriver::activate() {
  if (phase_ != Phase::configured) return drivers::DriverFailure{drivers::DriverError::lifecycle, "activate() before configure()"};
  world_.set_active(body_, true);
  world_.take_odometry(body_);   // the clock and the encoders start now
  world_.take_events(body_);
  phase_ = Phase::active;
  return std::nullopt;
}

drivers::BodyReading SimDriver::read() {
  drivers::BodyReading reading;
  reading.time = world_.time();
  if (phase_ != Phase::active) return reading;
  reading.odometry = world_.take_odometry(body_);
  reading.events = world_.take_events(body_);
  for (auto& e : injected_) reading.events.push_back(std::move(e));
  injected_.clear();
  world_.scan(body_, scan_.ranges);
  reading.scan = &scan_;
  return reading;
}

void SimDriver::write(const core::VelocityCommand& command, std::string_view goal) {
  if (phase_ != Phase::active) return;
  world_.command(body_, command.v, command.omega);
  world_.set_goal(body_, std::string(goal));
}

void SimDriver::deactivate() {
  if (phase_ != Phase::active) return;
  world_.command(body_, 0.0, 0.0);
  world_.set_active(body_, false);
  phase_ = Phase::inactive;
}

}  // namespace lost::sim

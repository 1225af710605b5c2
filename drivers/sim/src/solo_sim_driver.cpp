#include "lost/sim/solo_sim_driver.hpp"

namespace lost::sim {

SoloSimDriver::SoloSimDriver(const Scenario& scenario, std::string robot, std::function<double()> clock, std::uint64_t seed)
    : scenario_(scenario), robot_(std::move(robot)), clock_(std::move(clock)), seed_(seed) {}

std::optional<drivers::DriverFailure> SoloSimDriver::configure() {
  const ScenarioRobot* spec = nullptr;
  std::string names;
  for (const auto& r : scenario_.robots) {
    if (r.name == robot_) spec = &r;
    names += (names.empty() ? "" : ", ") + r.name;
  }
  if (!spec)
    return drivers::DriverFailure{drivers::DriverError::bad_config,
                                  "scenario " + scenario_.file.string() + " has no robot '" + robot_ + "' (it has " + names + ")"};
  world_ = std::make_unique<World>(scenario_.map, scenario_.places, BodyParams{}, LaserParams{}, seed_);
  const auto id = world_->add_body(spec->pose, spec->odometry);
  if (!id) return drivers::DriverFailure{drivers::DriverError::bad_config, "robot '" + robot_ + "' starts inside a wall"};
  body_ = std::make_unique<SimDriver>(*world_, *id);
  return body_->configure();
}

std::optional<drivers::DriverFailure> SoloSimDriver::activate() {
  if (!body_) return drivers::DriverFailure{drivers::DriverError::lifecycle, "activate() before configure()"};
  t0_ = clock_();
  return body_->activate();
}

drivers::BodyReading SoloSimDriver::read() {
  if (!body_) return {};
  const double target = clock_() - t0_;
  for (int i = 0; i < kMaxStepsPerRead && world_->time() + 0.5 * kStep <= target; ++i) world_->step(kStep);
  drivers::BodyReading reading = body_->read();
  reading.time = t0_ + world_->time();
  return reading;
}

void SoloSimDriver::write(const core::VelocityCommand& command, std::string_view goal) {
  if (body_) body_->write(command, goal);
}

void SoloSimDriver::deactivate() {
  if (body_) body_->deactivate();
}

void SoloSimDriver::inject_event(std::string event) {
  if (body_) body_->inject_event(std::move(event));
}

}  // namespace lost::sim

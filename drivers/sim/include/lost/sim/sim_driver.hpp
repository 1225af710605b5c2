#pragma once
// A Driver for one body of a World. The host advances the World (lost-sim
// steps one World for the whole team); the driver only exchanges commands and
// readings with its body.
#include <string>

#include "lost/drivers/driver.hpp"
#include "lost/sim/world.hpp"

namespace lost::sim {

class SimDriver : public drivers::Driver {
 public:
  SimDriver(World& world, BodyId body) : world_(world), body_(body) {}

  std::optional<drivers::DriverFailure> configure() override;
  std::optional<drivers::DriverFailure> activate() override;
  drivers::BodyReading read() override;
  void write(const core::VelocityCommand& command, std::string_view goal) override;
  void deactivate() override;
  void inject_event(std::string event) override { injected_.push_back(std::move(event)); }
  double time() const override { return world_.time(); }   // lost-sim steps in one thread

  BodyId body() const { return body_; }

 private:
  enum class Phase { created, configured, active, inactive };
  World& world_;
  BodyId body_;
  Phase phase_ = Phase::created;
  drivers::LaserScan scan_;
  std::vector<std::string> injected_;
};

}  // namespace lost::sim

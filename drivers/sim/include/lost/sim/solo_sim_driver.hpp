#pragma once
// A sim body for a robot that runs alone in its process (lost-agent with the
// sim driver): it owns a World holding just this body, in the scenario's map,
// and advances it to the body's clock on every read. The clock is the host's
// robot time; other robots of the team are not bodies here.
#include <functional>
#include <memory>

#include "lost/sim/scenario.hpp"
#include "lost/sim/sim_driver.hpp"

namespace lost::sim {

class SoloSimDriver : public drivers::Driver {
 public:
  // `clock` gives robot time (s); `robot` names the scenario's robot this body is.
  SoloSimDriver(const Scenario& scenario, std::string robot, std::function<double()> clock, std::uint64_t seed);

  std::optional<drivers::DriverFailure> configure() override;
  std::optional<drivers::DriverFailure> activate() override;
  drivers::BodyReading read() override;
  void write(const core::VelocityCommand& command, std::string_view goal) override;
  void deactivate() override;
  void inject_event(std::string event) override;
  double time() const override { return clock_(); }

  const World& world() const { return *world_; }

 private:
  const Scenario& scenario_;
  std::string robot_;
  std::function<double()> clock_;
  std::uint64_t seed_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SimDriver> body_;
  double t0_ = 0.0;
  static constexpr double kStep = 0.1;          // s of physics per world step
  static constexpr int kMaxStepsPerRead = 100;  // a stalled host does not make the world race
};

}  // namespace lost::sim

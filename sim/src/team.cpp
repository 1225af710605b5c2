#include "lost/team/team.hpp"

#include <cmath>

#include "lost/sim/shortest_path.hpp"

namespace lost::team {

std::vector<sim::ScenarioRobot> team_robots(const sim::Scenario& scenario, std::size_t n,
                                            std::optional<double> drift_deg_per_min) {
  const auto& listed = scenario.robots;
  if (n == 0) n = listed.size();
  std::vector<sim::ScenarioRobot> out(listed.begin(), listed.begin() + static_cast<std::ptrdiff_t>(std::min(n, listed.size())));
  for (std::size_t i = listed.size(); i < n; ++i) {
    sim::ScenarioRobot r = listed.back();
    r.name = "robot" + std::to_string(i + 1);
    r.start = out.back().start + 30.0;
    const double magnitude = std::abs(listed[i % listed.size()].odometry.drift_deg_per_min);
    r.odometry.drift_deg_per_min = (i % 2 == 0 ? 1.0 : -1.0) * magnitude;
    out.push_back(r);
  }
  if (drift_deg_per_min)
    for (auto& r : out) r.odometry.drift_deg_per_min = std::copysign(*drift_deg_per_min, r.odometry.drift_deg_per_min);
  return out;
}

Team::Team(const sim::Scenario& scenario, const TeamOptions& options)
    : scenario_(scenario),
      options_(options),
      specs_(team_robots(scenario, options.robots, options.drift_deg_per_min)),
      world_(scenario.map, scenario.places, sim::BodyParams{}, sim::LaserParams{}, options.seed),
      bus_(options.latency_s, options.loss, options.seed ^ 0xB0A7ULL),
      members_(specs_.size()),
      paths_(specs_.size()),
      pool_(options.threads) {
  for (auto& m : members_) {
    m.inbox = bus_.join();
    bus_.set_listening(m.inbox, false);
  }
}

void Team::try_start(std::size_t i) {
  Member& m = members_[i];
  const auto& spec = specs_[i];
  // Robots start one at a time from one spot: wait until the spot is clear.
  m.body = world_.add_body(spec.pose, spec.odometry);
  if (!m.body) return;
  m.driver = std::make_unique<sim::SimDriver>(world_, *m.body);
  m.driver->configure();
  m.driver->activate();
  core::AgentConfig config;
  config.name = spec.name;
  config.task = scenario_.task;
  config.start_event = spec.start_event;
  config.lost = options_.lost;
  config.controller = options_.controller;
  config.reading = options_.reading;
  config.compass = options_.compass;
  config.wheel_base_m = world_.body_params().wheel_base;
  config.seed = static_cast<std::uint32_t>(options_.seed * 7919 + i);
  m.agent = std::make_unique<core::Agent>(config, world_.time());
  m.started_s = world_.time();
  m.next_sample_s = world_.time();
  m.joining = true;   // it listens from its turn in this step's sends on (Team::step)
}

void Team::step() {
  const double now = world_.time();
  std::vector<std::size_t> running;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    if (!members_[i].agent && now + 1e-9 >= specs_[i].start) try_start(i);
    if (members_[i].agent) running.push_back(i);
  }
  // Each robot senses and thinks on its own: its body's readings, its inbox,
  // its Agent. What is sent now is due after the bus's latency, so no robot
  // hears another's trail of this step, whichever thread runs first.
  pool_.run(running.size(), [&](std::size_t k) {
    Member& m = members_[running[k]];
    const drivers::BodyReading reading = m.driver->read();
    core::StepInput in;
    in.now = now;
    in.odometry = reading.odometry;
    in.scan = reading.scan->view();
    in.events = reading.events;
    in.received = bus_.deliver(m.inbox, now);
    m.out = m.agent->step(in);
  });
  // What they do goes out in robot order: the world, the logs and the bus
  // (whose loss draws are seeded in that order) see the same run for any
  // thread count.
  for (const std::size_t i : running) {
    Member& m = members_[i];
    if (m.joining) {   // it hears the trails sent after its turn, as if the team had stepped one robot at a time
      bus_.set_listening(m.inbox, true);
      m.joining = false;
    }
    core::StepOutput& out = m.out;
    m.driver->write(out.command, m.agent->events().name(m.agent->task().goal()));
    const core::Pose2& truth = world_.true_pose(*m.body);
    for (const auto& trip : out.trips) trips_.push_back(report::trip_row(specs_[i].name, trip, m.agent->events()));
    if (out.broadcast) {
      for (const auto& c : out.broadcast->crumbs) crumbs_.push_back(CrumbRecord{i, now, c.event, c.d, c.location, truth.position});
      bus_.send(m.inbox, std::move(*out.broadcast), now);
    }
    if (now >= m.next_sample_s) {
      paths_[i].push_back(truth.position);
      m.next_sample_s += options_.path_sample_s;
    }
  }
  world_.step(options_.control_period_s);
}

std::vector<report::RobotLife> Team::lives() const {
  std::vector<report::RobotLife> out;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    out.push_back(report::RobotLife{specs_[i].name, m.agent ? m.started_s : 0.0, m.agent ? world_.time() : 0.0,
                                          m.body ? world_.distance_travelled(*m.body) : 0.0});
  }
  return out;
}

core::RejectCounts Team::rejected() const {
  core::RejectCounts total{};
  for (const Member& m : members_)
    if (m.agent)
      for (std::size_t k = 0; k < total.size(); ++k) total[k] += m.agent->counters().rejected[k];
  return total;
}

std::uint64_t Team::contacts() const {
  std::uint64_t n = 0;
  for (const Member& m : members_)
    if (m.body) n += world_.contacts(*m.body);
  return n;
}


}  // namespace lost::team

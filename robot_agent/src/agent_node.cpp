#include "lost/agent/agent_node.hpp"

#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "lost/dds/convert.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/ros2/ros2_driver.hpp"
#include "lost/sim/solo_sim_driver.hpp"

namespace lost::agent {

bool SenderThrottle::admit(const std::string& sender, double now) {
  auto it = buckets_.find(sender);
  if (it == buckets_.end()) {
    if (buckets_.size() >= max_senders_) return false;   // a flood of invented names
    it = buckets_.emplace(sender, Bucket{burst_, now}).first;
  }
  Bucket& b = it->second;
  b.tokens = std::min(burst_, b.tokens + std::max(0.0, now - b.last) * rate_);
  b.last = now;
  if (b.tokens < 1.0) return false;
  b.tokens -= 1.0;
  return true;
}

namespace {
double wall_seconds_since_epoch() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

AgentNode::AgentNode(const AgentFileConfig& config)
    : config_(config), throttle_(config.max_trails_per_s, 5.0, 4096) {
  // Robot time is time_scale x (wall - epoch): agents started by one launcher share it.
  const double epoch = config_.epoch > 0.0 ? config_.epoch : wall_seconds_since_epoch();
  wall_start_ = std::chrono::steady_clock::now();
  clock_offset_ = config_.time_scale * (wall_seconds_since_epoch() - epoch);

  core::AgentConfig ac;
  ac.name = config_.name;
  ac.lost = config_.lost;
  ac.controller = config_.controller;
  ac.reading = config_.reading;
  ac.compass = config_.compass;
  if (config_.driver_kind == "sim") {
    auto scenario = sim::load_scenario(config_.scenario);
    if (!scenario) throw dds::ConfigError(scenario.error().code.what());
    scenario_ = std::move(scenario).value();
    driver_ = std::make_unique<sim::SoloSimDriver>(scenario_, config_.robot, [this] { return scaled_wall_time(); },
                                                    std::hash<std::string>{}(config_.name));
    ac.task = scenario_.task;
    ac.start_event = scenario_.start_event;
    for (const auto& r : scenario_.robots)   // the driver checks that the scenario lists it
      if (r.name == config_.robot) ac.start_event = r.start_event;
  } else {
    ac.task = {"source", "home"};
    driver_ = std::make_unique<ros2::Ros2Driver>(
        config_.ros2,
        ros2::NodeConfig{config_.ros2.ros_domain, config_.profiles.string(), config_.ros2_participant_profile, config_.name},
        ac.wheel_base_m);
    // The controller stays within the base's limits.
    ac.controller.cruise_speed = std::min(ac.controller.cruise_speed, config_.ros2.max_speed_m_s);
    ac.controller.max_turn_rate = std::min(ac.controller.max_turn_rate, config_.ros2.max_turn_rad_s);
  }
  if (auto e = driver_->configure()) {
    const std::string what = config_.file.string() + ": driver: " + e->message;
    if (e->code == drivers::DriverError::bad_config) throw dds::ConfigError(what);
    throw std::runtime_error(what);
  }
  if (config_.task) ac.task = *config_.task;
  if (config_.start_event) ac.start_event = *config_.start_event;
  else if (config_.task || config_.driver_kind != "sim") ac.start_event = ac.task.back();
  ac.seed = static_cast<std::uint32_t>(std::hash<std::string>{}(config_.name));
  if (auto e = core::check_config(ac)) throw dds::ConfigError(config_.file.string() + ": " + e->message);

  if (!config_.state_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config_.state_dir, ec);
    if (ec) throw std::runtime_error(config_.file.string() + ": state_dir " + config_.state_dir.string() + ": " + ec.message());
    trip_index_ = TripCounter(config_.state_dir / (config_.name + ".trip"));
  }

  for (const auto& name : config_.operators) operator_tags_.insert(dds::member_tag(config_.team, name));
  dds::Endpoints endpoints;
  endpoints.trail_writer = endpoints.trail_reader = true;
  endpoints.trip_writer = endpoints.status_writer = endpoints.event_reader = true;
  dds_ = std::make_unique<dds::TeamParticipant>(
      dds::ParticipantConfig{config_.domain, config_.team, config_.profiles.string(), config_.participant_profile, config_.name,
                             config_.discovery_server, config_.interfaces, config_.security_enclave},
      endpoints);

  if (auto e = driver_->activate()) throw std::runtime_error("driver: " + e->message);
  agent_ = std::make_unique<core::Agent>(ac, robot_time());
  if (config_.driver_kind == "sim")
    spdlog::info("agent {} on team {} domain {}: driver sim ({}), time scale {}", config_.name, config_.team,
                 config_.domain, config_.scenario.string(), config_.time_scale);
  else
    spdlog::info("agent {} on team {} domain {}: driver ros2, ROS domain {}, namespace '{}'{}", config_.name, config_.team,
                 config_.domain, config_.ros2.ros_domain, config_.ros2.ns, config_.ros2.use_sim_time ? ", sim time" : "");
}

AgentNode::~AgentNode() {
  stop();
  if (reader_.joinable()) reader_.join();
  if (driver_) driver_->deactivate();
}

double AgentNode::robot_time() const { return driver_->time(); }

double AgentNode::scaled_wall_time() const {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return clock_offset_ + config_.time_scale * wall;
}

void AgentNode::stop() {
  running_ = false;
  stop_cv_.notify_all();
}

void AgentNode::read_network() {
  msg::TrailMsg trail;
  msg::TaskEvent event;
  std::string event_writer;
  bool by_its_robot = false;
  while (running_) {
    dds_->wait(std::chrono::milliseconds(100));
    while (dds_->take(trail, &by_its_robot)) {
      if (!by_its_robot) {   // a member writing as another (or an unknown writer)
        ++forged_;
        continue;
      }
      const std::string robot = trail.robot().to_string();
      if (robot == config_.name) continue;   // own echo: its crumbs are already in the Trail
      if (!throttle_.admit(robot, robot_time())) {
        ++throttled_;
        continue;
      }
      if (throttle_.senders() > mates_heard_) {   // when a team grows, and how long discovery took
        mates_heard_ = throttle_.senders();
        spdlog::info("first trail from {}: {} team-mates heard", robot, mates_heard_);
      }
      trails_.push(dds::from_msg(trail));
    }
    while (dds_->take(event, &event_writer)) {
      if (event.robot().to_string() != config_.name) continue;
      if (!operator_tags_.count(event_writer)) {   // a flood of Events from anyone would fake trips
        ++not_operator_;
        continue;
      }
      events_.push(event.event().to_string());
    }
  }
}

core::RejectCounts AgentNode::rejected_at_edge() const {
  core::RejectCounts at_edge{};
  at_edge[static_cast<std::size_t>(core::Reject::throttled)] = throttled_;
  at_edge[static_cast<std::size_t>(core::Reject::forged_sender)] = forged_;
  at_edge[static_cast<std::size_t>(core::Reject::undecodable)] = dds_->undecodable();
  at_edge[static_cast<std::size_t>(core::Reject::not_an_operator)] = not_operator_;
  return at_edge;
}

void AgentNode::warn_rejections(const core::RejectCounts& at_edge) {
  common::RejectionTotals totals;
  for (std::size_t k = 0; k < core::kRejectKinds; ++k)
    if (const auto n = at_edge[k] + agent_->counters().rejected[k]) totals[std::string(core::to_string(static_cast<core::Reject>(k)))] = n;
  if (outside_ignored_) totals["outside_event_not_the_goal"] = outside_ignored_;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  for (const auto& line : digest_.lines(wall, totals)) spdlog::warn("{}", line);
}

void AgentNode::publish_status(double now, const core::RejectCounts& at_edge) {
  msg::AgentStatus status = dds::status_msg(*agent_, now, at_edge);
  const drivers::BodyHealth health = driver_->health();
  if (!health.stop_reason.empty()) status.state("safety_stop");
  status.start_time(std::min(started_, now));
  status.outside_event(outside_event_);
  status.outside_event_time(outside_event_time_);
  for (const auto& [name, count] : health.faults) {
    msg::RejectCount fault;
    fault.reason(name);
    fault.count(static_cast<std::uint32_t>(std::min<std::uint64_t>(count, UINT32_MAX)));
    if (status.body_faults().size() < 16) status.body_faults().push_back(fault);
  }
  dds_->write(status);
}

void AgentNode::show_mind() {
  drivers::MindView view;
  view.pose = agent_->pose();
  if (const auto& hint = agent_->last_hint()) view.hint = hint->target;
  std::vector<core::Hint> way;
  agent_->trail().descend(agent_->task().goal(), agent_->pose().position, config_.lost.read_radius_m, 200, way);
  for (const core::Hint& crumb : way) view.trail.push_back(crumb.target);
  driver_->show(view);
}

void AgentNode::wait_for_robot_time(double t) {
  // 10 Hz of the body's clock. The sim driver's runs time_scale times faster
  // than the wall, exactly; a ROS clock (use_sim_time) runs at whatever rate
  // its simulation keeps, so it is polled in short slices. A ROS clock that
  // stops (its simulation died) still gets a step every kFrozen of wall time,
  // so that the driver's safety stop and the status go on. The sim driver's
  // clock is the host's own, scaled: it never stops, and below time scale 1
  // a step is longer than kFrozen.
  constexpr auto kSlice = std::chrono::milliseconds(5);
  constexpr auto kFrozen = std::chrono::milliseconds(100);
  const bool own_clock = config_.driver_kind == "sim";
  const double rate = own_clock ? config_.time_scale : 1.0;
  const auto give_up = std::chrono::steady_clock::now() + kFrozen;
  std::unique_lock lock(stop_mutex_);
  while (running_) {
    const double ahead = t - robot_time();
    if (ahead <= 0.0 || (!own_clock && std::chrono::steady_clock::now() >= give_up)) return;
    auto wait = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(ahead / rate));
    if (!own_clock) wait = std::min<std::chrono::steady_clock::duration>(wait, kSlice);
    stop_cv_.wait_for(lock, wait, [this] { return !running_.load(); });
  }
}

void AgentNode::run() {
  running_ = true;
  reader_ = std::thread([this] { read_network(); });
  sd_notify(0, "READY=1");
  const double period = 0.1;   // s of robot time
  double next_status = robot_time();
  double next_step = robot_time();
  started_ = driver_->time();
  while (running_) {
    drivers::BodyReading reading = driver_->read();
    for (auto& e : events_.drain()) {
      // The task takes only its goal's Event (or, knowing none, any of its own).
      const auto id = agent_->events().find(e);
      if (!id || !agent_->task().accepts(*id)) {   // the first said whole; the rest in the digest
        if (++outside_ignored_ == 1)
          spdlog::warn("Event '{}' from outside ignored: the goal is {}", e, agent_->events().name(agent_->task().goal()));
        continue;
      }
      outside_event_ = e;
      outside_event_time_ = reading.time;
      reading.events.push_back(std::move(e));
    }
    const std::vector<core::TrailPacket> received = trails_.drain();
    std::vector<const core::TrailPacket*> pointers;
    pointers.reserve(received.size());
    for (const auto& p : received) pointers.push_back(&p);

    core::StepInput in;
    in.now = reading.time;
    in.odometry = reading.odometry;
    if (reading.scan) in.scan = reading.scan->view();
    in.events = reading.events;
    in.received = pointers;
    core::StepOutput out = agent_->step(in);
    driver_->write(out.command, agent_->events().name(agent_->task().goal()));

    if (out.broadcast) dds_->write(dds::to_msg(*out.broadcast));
    for (const auto& trip : out.trips) {
      report::TripRow row = report::trip_row(config_.name, trip, agent_->events());
      row.index = trip_index_.next();   // unique over restarts, not only in this life
      try {
        trip_index_.advance();
      } catch (const std::exception& e) {   // the trip still goes out; only a restart could repeat its index
        spdlog::error("{}", e.what());
      }
      dds_->write(dds::to_msg(row));
      spdlog::info("trip {}: {} -> {} in {:.1f} s, {:.1f} m", row.index, row.from, row.to, row.duration_s(), row.distance_m);
    }
    if (reading.time >= next_status) {
      const core::RejectCounts at_edge = rejected_at_edge();
      publish_status(reading.time, at_edge);
      warn_rejections(at_edge);
      show_mind();
      next_status = reading.time + 1.0;
    }
    sd_notify(0, "WATCHDOG=1");

    wait_for_robot_time(next_step += period);
    if (const double behind = robot_time() - next_step; behind > 0.0) {   // fell behind: no burst
      next_step += behind;
      if (behind >= period) {
        ++late_steps_;
        late_s_ += behind;
      }
    }
  }
  if (reader_.joinable()) reader_.join();
  driver_->deactivate();
  if (late_steps_ > 0)   // the host could not keep this time scale: the body was steered in coarser steps
    spdlog::warn("{} of its steps began late, by {:.1f} s of robot time in all (time scale {})", late_steps_, late_s_,
                 config_.time_scale);
  spdlog::info("agent {} stopped after {} trips", config_.name, agent_->task().trips());
}

}  // namespace lost::agent

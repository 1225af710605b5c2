#include "lost/agent/agent_node.hpp"

#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "lost/dds/convert.hpp"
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

  auto scenario = sim::load_scenario(config_.scenario);
  if (!scenario) throw std::runtime_error(scenario.error().code.what());
  scenario_ = std::move(scenario).value();
  driver_ = std::make_unique<sim::SoloSimDriver>(scenario_, config_.robot, [this] { return robot_time(); },
                                                  std::hash<std::string>{}(config_.name));
  if (auto e = driver_->configure()) throw std::runtime_error(config_.file.string() + ": driver: " + e->message);

  core::AgentConfig ac;
  ac.name = config_.name;
  ac.task = scenario_.task;
  ac.start_event = scenario_.start_event;
  for (const auto& r : scenario_.robots)   // the driver has checked that the scenario lists it
    if (r.name == config_.robot) ac.start_event = r.start_event;
  ac.lost = config_.lost;
  ac.controller = config_.controller;
  ac.reading = config_.reading;
  ac.seed = static_cast<std::uint32_t>(std::hash<std::string>{}(config_.name));
  if (auto e = core::check_config(ac)) throw std::runtime_error(config_.file.string() + ": " + e->message);

  if (!config_.state_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config_.state_dir, ec);
    if (ec) throw std::runtime_error(config_.file.string() + ": state_dir " + config_.state_dir.string() + ": " + ec.message());
    trip_index_ = TripCounter(config_.state_dir / (config_.name + ".trip"));
  }

  dds::Endpoints endpoints;
  endpoints.trail_writer = endpoints.trail_reader = true;
  endpoints.trip_writer = endpoints.status_writer = endpoints.event_reader = true;
  dds_ = std::make_unique<dds::TeamParticipant>(
      dds::ParticipantConfig{config_.domain, config_.team, config_.profiles.string(), config_.participant_profile, config_.name,
                             config_.discovery_server, config_.interfaces},
      endpoints);

  if (auto e = driver_->activate()) throw std::runtime_error("driver: " + e->message);
  agent_ = std::make_unique<core::Agent>(ac, robot_time());
  spdlog::info("agent {} on team {} domain {}: driver sim ({}), time scale {}", config_.name, config_.team,
               config_.domain, config_.scenario.string(), config_.time_scale);
}

AgentNode::~AgentNode() {
  stop();
  if (reader_.joinable()) reader_.join();
  if (driver_) driver_->deactivate();
}

double AgentNode::robot_time() const {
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
  while (running_) {
    dds_->wait(std::chrono::milliseconds(100));
    while (dds_->take(trail)) {
      core::TrailPacket packet = dds::from_msg(trail);
      if (packet.robot == config_.name) continue;   // own echo: its crumbs are already in the Trail
      if (!throttle_.admit(packet.robot, robot_time())) {
        ++throttled_;
        continue;
      }
      trails_.push(std::move(packet));
    }
    while (dds_->take(event))
      if (event.robot().to_string() == config_.name) events_.push(event.event().to_string());
  }
}

void AgentNode::publish_status(double now) { dds_->write(dds::status_msg(*agent_, now, throttled_)); }

void AgentNode::run() {
  running_ = true;
  reader_ = std::thread([this] { read_network(); });
  sd_notify(0, "READY=1");
  const double period = 0.1;   // s of robot time
  double next_status = robot_time();
  auto next_wake = std::chrono::steady_clock::now();
  while (running_) {
    drivers::BodyReading reading = driver_->read();
    for (auto& e : events_.drain()) reading.events.push_back(std::move(e));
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
      core::report::TripRow row = core::report::trip_row(config_.name, trip, agent_->events());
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
      publish_status(reading.time);
      next_status = reading.time + 1.0;
    }
    sd_notify(0, "WATCHDOG=1");

    // 10 Hz of robot time: the wall period shrinks with the time scale.
    next_wake += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(period / config_.time_scale));
    if (next_wake < std::chrono::steady_clock::now()) next_wake = std::chrono::steady_clock::now();   // fell behind: no burst
    std::unique_lock lock(stop_mutex_);
    stop_cv_.wait_until(lock, next_wake, [this] { return !running_.load(); });
  }
  if (reader_.joinable()) reader_.join();
  driver_->deactivate();
  spdlog::info("agent {} stopped after {} trips", config_.name, agent_->task().trips());
}

}  // namespace lost::agent

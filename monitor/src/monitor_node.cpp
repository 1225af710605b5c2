#include "lost/monitor/monitor_node.hpp"

#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <sys/ioctl.h>
#include <unistd.h>

#include "lost/core/merge.hpp"
#include "lost/dds/convert.hpp"
#include "lost/monitor/validate.hpp"

namespace lost::monitor {

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
bool same_places(const std::vector<core::NamedPlace>& a, const std::vector<core::NamedPlace>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].event != b[i].event || (a[i].location - b[i].location).norm() > 1e-3) return false;
  return true;
}
}  // namespace

MonitorNode::MonitorNode(const MonitorConfig& config)
    : config_(config),
      dds_(std::make_unique<dds::TeamParticipant>(
          dds::ParticipantConfig{config.domain, config.team, config.profiles.string(), config.participant_profile,
                                 "lost-monitor", config.discovery_server, config.interfaces, config.security_enclave},
          dds::Endpoints{.trail_reader = true, .trip_reader = true, .status_reader = true,
                         .event_writer = config.http && !config.http->token.empty()})),
      lock_(config.out_dir, "monitor.lock"),
      trips_(config.out_dir / "trips.csv"),
      crumbs_(config.out_dir / "crumbs.csv", kCrumbsHeader),
      statuses_(config.out_dir / "status.csv", kStatusHeader),
      view_(report::FrameTracker(core::TrailLimits{}, config.reference)),
      events_(config.events),
      digest_(config.warn_interval_s) {
  // The history the logs hold comes back first, so the console and the
  // figures start where the last monitor stopped.
  for (const auto& record : statuses_.existing().records)
    if (auto s = parse_status(record.fields)) view_.on_status(*s, 0.0);
  for (const auto& t : trips_.trips()) view_.on_trip(t);
  if (trips_.reloaded() > 0) spdlog::info("{}: {} trips already logged", trips_.path().string(), trips_.reloaded());

  spdlog::info("monitor on team {} domain {}: logging to {}", config_.team, config_.domain, config_.out_dir.string());
  if (config_.http) {
    web_options_ = report::WebOptions{config_.team, config_.optimal_trip_s, 5.0, !config_.http->token.empty()};
    trips_published_ = view_.trips().size();   // a new page's snapshot has them
    web_ = std::make_unique<WebConsole>(*config_.http, web_source());
    spdlog::info("web console at http://{}:{}/", config_.http->address, web_->port());
  }
}

WebSource MonitorNode::web_source() {
  WebSource source;
  const auto now = [] { return wall_now(); };
  source.team = [this, now] {
    std::lock_guard lock(view_mutex_);
    return report::team_json(view_, now(), web_options_, counters_.rejected).dump();
  };
  source.trips = [this](std::size_t since) {
    std::lock_guard lock(view_mutex_);
    return report::trips_json(view_, since).dump();
  };
  source.robot = [this, now](const std::string& name) -> std::optional<std::string> {
    std::lock_guard lock(view_mutex_);
    const auto robot = report::robot_json(view_, name, now(), web_options_);
    return robot ? std::optional<std::string>(robot->dump()) : std::nullopt;
  };
  source.snapshot = [this, now] {
    std::lock_guard lock(view_mutex_);
    return nlohmann::json{{"team", report::team_json(view_, now(), web_options_, counters_.rejected)},
                          {"trips", report::trips_json(view_, 0, view_.trips().size())},
                          {"map", report::map_json(view_)},
                          {"drift", report::drift_json(view_)}}
        .dump();
  };
  if (config_.http && !config_.http->token.empty()) source.send_event = [this](const std::string& robot, const std::string& event) {
    return send_event(robot, event);
  };
  return source;
}

std::optional<std::string> MonitorNode::send_event(const std::string& robot, const std::string& event) {
  {
    // As lost-ctl without --force: a robot heard, and the Event its goal.
    std::lock_guard lock(view_mutex_);
    const auto it = view_.robots().find(robot);
    if (it == view_.robots().end() || !it->second.status) return "no robot '" + robot + "' has sent a status";
    if (it->second.status->goal != event)
      return robot + "'s goal is " + it->second.status->goal + ", and an agent takes only its goal's Event";
  }
  if (dds_->matched_event_readers() == 0) return "no agent's lost/event reader is matched";
  msg::TaskEvent m;
  m.robot(robot);
  m.event(event);
  if (!dds_->write(m)) return "the Event could not be written";
  spdlog::info("web console: sent {} to {}", event, robot);
  return std::nullopt;
}

void MonitorNode::publish_trips() {
  std::string trips;
  {
    std::lock_guard lock(view_mutex_);
    if (view_.trips().size() <= trips_published_) return;
    const auto json = report::trips_json(view_, trips_published_, view_.trips().size());
    trips_published_ = json["next"].get<std::size_t>();
    trips = json.dump();
  }
  web_->publish("trips", trips);   // outside the view's lock: the console takes its own
}

void MonitorNode::publish_state(double wall_s) {
  std::string team, map;
  {
    std::lock_guard lock(view_mutex_);
    team = report::team_json(view_, wall_s, web_options_, counters_.rejected).dump();
    map = report::map_delta_json(view_, map_cursor_).dump();
  }
  web_->publish("map", map);
  web_->publish("team", team);
}

MonitorNode::~MonitorNode() { stop(); }

void MonitorNode::stop() { running_ = false; }

void MonitorNode::reject(const std::string& robot, const std::string& what) {
  ++counters_.rejected[what];
  if (core::is_plain_name(robot)) view_.on_reject(robot);
  spdlog::debug("rejected a sample from '{}': {}", robot, what);
}

bool MonitorNode::in_team(const std::string& robot) const {
  return config_.robots.empty() || std::find(config_.robots.begin(), config_.robots.end(), robot) != config_.robots.end();
}

void MonitorNode::warn_rejections(double wall_s) {
  if (const auto n = dds_->undecodable()) {   // dropped inside DDS, counted there
    std::lock_guard lock(view_mutex_);
    counters_.rejected["undecodable"] = n;
  }
  auto totals = counters_.rejected;
  if (counters_.trips_conflict) totals["trip/conflict"] = counters_.trips_conflict;   // kept the first; not a rejection
  for (const auto& line : digest_.lines(wall_s, totals)) spdlog::warn("{}", line);
}

void MonitorNode::take_all(double wall_s) {
  // A sample's robot must be the member that wrote it (dds/team_participant.hpp).
  bool by_its_robot = false;
  msg::TripEvent trip_msg;
  while (dds_->take(trip_msg, &by_its_robot)) {
    const auto trip = dds::from_msg(trip_msg);
    if (const auto bad = check_trip(trip)) {
      reject(trip.robot, "trip/" + std::string(to_string(*bad)));
      continue;
    }
    if (!by_its_robot) {
      reject("", "trip/forged_sender");
      continue;
    }
    if (!in_team(trip.robot)) {
      reject("", "trip/not_in_team");
      continue;
    }
    switch (trips_.append(trip)) {
      case TripLog::Outcome::written:
        ++counters_.trips_written;
        view_.on_trip(trip);
        spdlog::info("trip {} #{}: {} -> {} in {:.1f} s, {:.1f} m", trip.robot, trip.index, trip.from, trip.to,
                     trip.duration_s(), trip.distance_m);
        break;
      case TripLog::Outcome::duplicate: ++counters_.trips_duplicate; break;
      case TripLog::Outcome::conflict:   // told in the digest, as trip/conflict
        if (++counters_.trips_conflict == 1)
          spdlog::warn("trip {} #{} arrived again with other times; kept the first (does the agent keep a state_dir?)",
                       trip.robot, trip.index);
        break;
    }
  }
  msg::AgentStatus status_msg;
  while (dds_->take(status_msg, &by_its_robot)) {
    const auto status = dds::from_msg(status_msg);
    if (const auto bad = check_status(status, core::TrailLimits{})) {
      reject(status.robot, "status/" + std::string(to_string(*bad)));
      continue;
    }
    if (!by_its_robot) {
      reject("", "status/forged_sender");
      continue;
    }
    if (!in_team(status.robot)) {
      reject("", "status/not_in_team");
      continue;
    }
    ++counters_.statuses;
    // The log keeps a robot's status once per period of its time, and whenever
    // its trips, goal or Places change: the live view takes every one.
    auto& logged = last_logged_[status.robot];
    if (!logged || logged->trips != status.trips || logged->goal != status.goal ||
        !same_places(logged->places, status.places) ||
        std::abs(status.stamp_s - logged->stamp_s) >= config_.status_log_period_s) {
      statuses_.append(status_line(status, wall_s));
      logged = status;
    }
    view_.on_status(status, wall_s);
    const auto& move = view_.robots().at(status.robot).outside_move;
    if (move && move->wall_s == wall_s) spdlog::info("{}: {}", status.robot, report::describe(*move));
  }
  msg::TrailMsg trail_msg;
  while (dds_->take(trail_msg, &by_its_robot)) {
    const auto packet = dds::from_msg(trail_msg);
    if (!by_its_robot || !in_team(packet.robot)) {   // before it teaches the monitor any Event
      reject("", by_its_robot ? "trail/not_in_team" : "trail/forged_sender");
      continue;
    }
    if (config_.events.empty())   // no task given: learn the team's Events, plain names only
      for (const auto& p : packet.places)
        if (core::is_plain_name(p.event) && events_.size() < core::TrailLimits{}.max_places) events_.intern(p.event);
    const auto checked = core::check_packet(packet, events_, core::TrailLimits{});
    if (!checked || !core::is_plain_name(packet.robot)) {
      reject(packet.robot, "trail/" + std::string(checked ? "bad_sender" : core::to_string(checked.error().code)));
      continue;
    }
    for (const auto& c : packet.crumbs) {
      crumbs_.append(crumb_line(CrumbRow{packet.robot, wall_s, packet.stamp, c.event, c.d, c.location}));
      ++counters_.crumbs;
      view_.on_crumb(packet.robot, packet.stamp, c.location);
    }
  }
}

void MonitorNode::draw(double wall_s, bool final) {
  if (config_.console == ConsoleMode::off) return;
  report::ConsoleOptions options;
  options.ansi = config_.console == ConsoleMode::table;
  options.optimal_trip_s = config_.optimal_trip_s;
  options.colour = std::getenv("NO_COLOR") == nullptr && isatty(STDOUT_FILENO) == 1;
  winsize size{};   // asked each time: the terminal may have been resized
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) options.width = size.ws_col;
  const std::string text = report::render_console(view_, wall_s, options);
  std::fwrite(text.data(), 1, text.size(), stdout);
  if (final && options.ansi) std::fputs("\n", stdout);
  std::fflush(stdout);
}

void MonitorNode::run() {
  running_ = true;
  sd_notify(0, "READY=1");
  const double start = wall_now();
  double next_draw = start;
  while (running_) {
    dds_->wait(std::chrono::milliseconds(100));
    const double now = wall_now();
    {
      std::lock_guard lock(view_mutex_);
      take_all(now);
    }
    if (web_) publish_trips();
    if (now >= next_draw) {
      if (web_) publish_state(now);
      crumbs_.flush(false);
      statuses_.flush(false);
      draw(now, false);
      warn_rejections(now);
      sd_notify(0, "WATCHDOG=1");
      next_draw = now + 1.0;
    }
    if (config_.duration_s > 0.0 && now - start >= config_.duration_s) break;
  }
  crumbs_.flush(true);
  statuses_.flush(true);
  draw(wall_now(), true);
  warn_rejections(wall_now());
  std::uint64_t rejected = 0;
  std::string reasons;
  for (const auto& [what, n] : counters_.rejected) {
    rejected += n;
    reasons += (reasons.empty() ? " (" : ", ") + what + " " + std::to_string(n);
  }
  if (!reasons.empty()) reasons += ")";
  spdlog::info("monitor stopped: {} trips logged ({} repeats dropped, {} conflicts), {} statuses, {} crumbs; "
               "{} samples rejected by the monitor{}",
               counters_.trips_written, counters_.trips_duplicate, counters_.trips_conflict, counters_.statuses,
               counters_.crumbs, rejected, reasons);
}

}  // namespace lost::monitor

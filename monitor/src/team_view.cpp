#include "lost/monitor/team_view.hpp"

#include <algorithm>
#include <cstdio>

namespace lost::monitor {

namespace rep = core::report;

void TeamView::on_status(const rep::StatusRow& status, double wall_s) {
  RobotView& r = robots_[status.robot];
  if (!r.status || status.distance_m + 1e-6 < r.status->distance_m || status.trips < r.status->trips) {
    // A first status, or an agent that started again from zero: a new life.
    if (r.status) r.banked_distance_m += r.status->distance_m;
    if (!r.status) r.first_stamp_s = status.stamp_s;
    ++r.lives;
  }
  r.status = status;
  r.status_wall_s = wall_s;
  r.first_stamp_s = std::min(r.first_stamp_s, status.stamp_s);
  r.last_stamp_s = std::max(r.last_stamp_s, status.stamp_s);
  robot_time_ = std::max(robot_time_, status.stamp_s);
  frames_.observe(status.robot, status.stamp_s, status.places);
}

void TeamView::on_trip(const rep::TripRow& trip) {
  ++robots_[trip.robot].trips;
  trips_.push_back(trip);
  robot_time_ = std::max(robot_time_, trip.end_s);
}

void TeamView::on_crumb(const std::string& robot) { ++robots_[robot].crumbs; }
void TeamView::on_reject(const std::string& robot) { ++robots_[robot].rejected; }

std::vector<rep::RobotLife> TeamView::lives() const {
  std::vector<rep::RobotLife> out;
  for (const auto& [name, r] : robots_) {
    rep::RobotLife life{name, r.first_stamp_s, r.last_stamp_s, r.distance_m()};
    if (!r.status) {   // no status logged: the trips bound its life
      life.start_s = life.end_s = 0.0;
      bool first = true;
      for (const auto& t : trips_) {
        if (t.robot != name) continue;
        life.start_s = first ? t.start_s : std::min(life.start_s, t.start_s);
        life.end_s = first ? t.end_s : std::max(life.end_s, t.end_s);
        life.distance_m += t.distance_m;
        first = false;
      }
    }
    out.push_back(life);
  }
  return out;
}

rep::TeamStats TeamView::stats() const { return rep::team_stats(trips_, lives(), robot_time_); }

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}
}  // namespace

std::string render_console(const TeamView& view, double wall_now_s, const ConsoleOptions& options) {
  const auto stats = view.stats();
  std::size_t online = 0;
  for (const auto& [name, r] : view.robots())
    if (wall_now_s - r.status_wall_s <= options.offline_after_s) ++online;
  std::string tph;
  for (std::size_t h = 0; h < stats.trips_per_hour.size(); ++h) tph += (h ? " " : "") + std::to_string(stats.trips_per_hour[h]);
  std::string team = "t " + fmt("%.1f", view.robot_time() / 60.0) + " min  robots " + std::to_string(online) + "/" +
                     std::to_string(view.robots().size()) + " online  trips " + std::to_string(stats.total_trips) +
                     "  per hour [" + tph + "]";
  if (stats.mean_trip_s) team += "  mean " + fmt("%.1f", *stats.mean_trip_s) + " s";
  if (stats.mean_trip_s && options.optimal_trip_s)
    team += "  efficiency " + fmt("%.1f", 100.0 * *options.optimal_trip_s / *stats.mean_trip_s) + "%";
  if (!options.ansi) return team + "\n";

  std::string out = "\x1b[H\x1b[2J";   // home, clear: redraw in place
  out += "LOST team monitor   (frame: rotation and scale against " +
         (view.frames().reference().empty() ? std::string("-") : view.frames().reference()) + ")\n\n";
  out += "robot            online   state      goal       trips  dist(m)  life(min)  event age(s)  rejected  frame\n";
  for (const auto& [name, r] : view.robots()) {
    const bool is_online = wall_now_s - r.status_wall_s <= options.offline_after_s;
    std::string line = pad(name, 17) + pad(is_online ? "online" : "OFFLINE", 9);
    if (r.status) {
      line += pad(r.status->state, 11) + pad(r.status->goal, 11);
    } else {
      line += pad("-", 11) + pad("-", 11);
    }
    line += pad(std::to_string(r.trips), 7) + pad(fmt("%.1f", r.distance_m()), 9) +
            pad(fmt("%.1f", (r.last_stamp_s - r.first_stamp_s) / 60.0), 11);
    line += pad(r.status ? fmt("%.0f", r.status->stamp_s - r.status->last_event_s) : "-", 14);
    line += pad(std::to_string((r.status ? r.status->rejected : 0) + r.rejected), 10);
    if (const auto f = view.frames().current(name))
      line += fmt("%+.1f deg", f->rotation_deg) + fmt(" x%.3f", f->scale);
    else
      line += "-";
    out += line + "\n";
  }
  return out + "\n" + team + "\n";
}

}  // namespace lost::monitor

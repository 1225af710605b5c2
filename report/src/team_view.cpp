#include "lost/report/team_view.hpp"

#include <algorithm>
#include <cstdio>

namespace lost::report {

namespace {
const core::Vec2* place_of(const StatusRow& s, const std::string& event) {
  for (const auto& p : s.places)
    if (p.event == event) return &p.location;
  return nullptr;
}
}  // namespace

RobotView* TeamView::robot(const std::string& name) {
  const auto it = robots_.find(name);
  if (it != robots_.end()) return &it->second;
  if (robots_.size() >= kMaxRobots) {
    ++ignored_;
    return nullptr;
  }
  return &robots_[name];
}

void TeamView::on_status(const StatusRow& status, double wall_s) {
  RobotView* known = robot(status.robot);
  if (known == nullptr) return;
  RobotView& r = *known;
  // An Event from outside, taken since the last status: did it move a Place?
  if (r.status && !status.outside_event.empty() &&
      (status.outside_event != r.status->outside_event || status.outside_event_s != r.status->outside_event_s)) {
    const core::Vec2* before = place_of(*r.status, status.outside_event);
    const core::Vec2* after = place_of(status, status.outside_event);
    if (after && !before) r.outside_move = OutsideMove{status.outside_event, std::nullopt, wall_s};
    if (after && before) r.outside_move = OutsideMove{status.outside_event, (*after - *before).norm(), wall_s};
  }
  if (!r.status || status.distance_m + 1e-6 < r.status->distance_m || status.trips < r.status->trips) {
    // A first status, or an agent that started again from zero: a new life.
    if (r.status) r.banked_distance_m += r.status->distance_m;
    if (!r.status) r.first_stamp_s = std::min(status.stamp_s, status.started_s);
    ++r.lives;
  }
  r.status = status;
  r.status_wall_s = wall_s;
  r.first_stamp_s = std::min({r.first_stamp_s, status.stamp_s, status.started_s});   // the robot's own clock
  r.last_stamp_s = std::max(r.last_stamp_s, status.stamp_s);
  robot_time_ = std::max(robot_time_, status.stamp_s);
  frames_.observe(status.robot, status.stamp_s, status.places);
  if (r.poses_on_map.empty() || status.stamp_s - r.poses_on_map.back().t_s >= map_.pose_period_s ||
      status.stamp_s < r.poses_on_map.back().t_s)   // a new life's clock
    if (const auto at = on_map(status.robot, status.position)) {
      r.poses_on_map.push_back({status.stamp_s, *at});
      ++r.poses_placed;
      while (r.poses_on_map.size() > map_.max_poses) r.poses_on_map.pop_front();
    }
  while (!r.crumbs_on_map.empty() && r.crumbs_on_map.front().t_s < status.stamp_s - map_.crumb_window_s)
    r.crumbs_on_map.pop_front();
}

std::optional<core::Vec2> TeamView::on_map(const std::string& robot, const core::Vec2& own) const {
  const auto frame = frames_.current(robot);
  if (!frame) return std::nullopt;
  return frame->to_reference.apply(own);
}

void TeamView::on_trip(const TripRow& trip) {
  RobotView* r = robot(trip.robot);
  if (r == nullptr) return;
  ++r->trips;
  trips_.push_back(trip);
  robot_time_ = std::max(robot_time_, trip.end_s);
}

void TeamView::on_crumb(const std::string& name, double t_s, const core::Vec2& at) {
  RobotView* r = robot(name);
  if (r == nullptr) return;
  ++r->crumbs;
  const auto mapped = on_map(name, at);
  if (!mapped) {
    ++unplaced_;
    return;
  }
  r->crumbs_on_map.push_back({t_s, *mapped});
  ++r->crumbs_placed;
  while (r->crumbs_on_map.size() > map_.max_crumbs ||
         (!r->crumbs_on_map.empty() && r->crumbs_on_map.front().t_s < t_s - map_.crumb_window_s))
    r->crumbs_on_map.pop_front();
}
void TeamView::on_reject(const std::string& robot) {
  // Only a robot the view knows: hostile samples may name any robot, and each
  // new name would otherwise be a row, without bound.
  if (const auto it = robots_.find(robot); it != robots_.end()) ++it->second.rejected;
}

std::vector<RobotLife> TeamView::lives() const {
  std::vector<RobotLife> out;
  for (const auto& [name, r] : robots_) {
    RobotLife life{name, r.first_stamp_s, r.last_stamp_s, r.distance_m()};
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

TeamStats TeamView::stats() const { return team_stats(trips_, lives(), robot_time_); }

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// One column of the table: its header, how much it is needed (0: always
// shown; higher numbers go first when the terminal is narrow), and a cell.
struct Cell {
  std::string text;
  const char* colour = nullptr;   // an SGR code, e.g. "31" for red
};
struct Column {
  std::string header;
  int need;
  std::vector<Cell> cells;
  std::size_t width() const {
    std::size_t w = header.size();
    for (const auto& c : cells) w = std::max(w, c.text.size());
    return w;
  }
};

constexpr const char* kRed = "1;31";
constexpr const char* kYellow = "33";

// Words joined with `sep` into lines of at most `width` columns.
std::string wrap(const std::vector<std::string>& parts, const std::string& sep, std::size_t width) {
  std::string out, line;
  for (const auto& p : parts) {
    if (!line.empty() && line.size() + sep.size() + p.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : sep) + p;
  }
  return out + line + "\n";
}
}  // namespace

std::string describe(const OutsideMove& m) {
  if (!m.moved_m) return "its Place " + m.event + " was set by an outside Event";
  if (*m.moved_m < 0.05) return "took " + m.event + " as an outside Event; its Place stays";
  return "its Place " + m.event + " moved " + fmt("%.1f", *m.moved_m) + " m by an outside Event";
}

std::string render_console(const TeamView& view, double wall_now_s, const ConsoleOptions& options) {
  const auto stats = view.stats();
  std::size_t online = 0;
  for (const auto& [name, r] : view.robots())
    if (wall_now_s - r.status_wall_s <= options.offline_after_s) ++online;
  std::string per_hour = "trips per hour:";
  for (std::size_t h = 0; h < stats.trips_per_hour.size(); ++h)
    per_hour += (h ? ", h" : " h") + std::to_string(h + 1) + " " + std::to_string(stats.trips_per_hour[h]);
  std::vector<std::string> summary{"robot time " + fmt("%.1f", view.robot_time() / 60.0) + " min",
                                   "robots " + std::to_string(online) + "/" + std::to_string(view.robots().size()) +
                                       " online",
                                   "trips " + std::to_string(stats.total_trips)};
  if (!stats.trips_per_hour.empty()) summary.push_back(per_hour);
  if (stats.mean_trip_s) summary.push_back("mean trip " + fmt("%.1f", *stats.mean_trip_s) + " s");
  if (stats.mean_trip_s && options.optimal_trip_s)
    summary.push_back("efficiency " + fmt("%.1f", 100.0 * *options.optimal_trip_s / *stats.mean_trip_s) + "%");
  if (!options.ansi) {
    std::string line;
    for (const auto& p : summary) line += (line.empty() ? "" : "  ") + p;
    return line + "\n";
  }

  const std::string& reference = view.frames().reference();
  // Needs: 0 always shown; the highest goes first when the terminal is narrow.
  std::vector<Column> cols{{"robot", 0, {}},   {"state", 0, {}},   {"goal", 0, {}},    {"trips", 0, {}},
                           {"life/min", 1, {}}, {"rot/deg", 2, {}}, {"scale", 4, {}},   {"rej.agt", 3, {}},
                           {"rej.mon", 3, {}},  {"dist/m", 5, {}},  {"ev.age/s", 6, {}}};
  std::vector<std::string> notes;
  for (const auto& [name, r] : view.robots()) {
    const bool is_online = wall_now_s - r.status_wall_s <= options.offline_after_s;
    const std::string state = r.status ? r.status->state : "-";
    const char* state_colour = !is_online                                         ? kRed
                               : state == "panic" || state == "safety_stop"       ? kRed
                               : state == "explore"                               ? kYellow
                                                                                  : nullptr;
    cols[0].cells.push_back({name});
    cols[1].cells.push_back({is_online ? state : "OFFLINE", state_colour});
    cols[2].cells.push_back({r.status ? r.status->goal : "-"});
    cols[3].cells.push_back({std::to_string(r.trips)});
    cols[4].cells.push_back({fmt("%.1f", (r.last_stamp_s - r.first_stamp_s) / 60.0)});
    const auto f = view.frames().current(name);
    cols[5].cells.push_back({name == reference ? "ref" : f ? fmt("%+.1f", f->rotation_deg) : "-"});
    cols[6].cells.push_back({name == reference ? "ref" : f ? fmt("%.3f", f->scale) : "-"});
    cols[7].cells.push_back({std::to_string(r.status ? r.status->rejected : 0)});
    cols[8].cells.push_back({std::to_string(r.rejected)});
    cols[9].cells.push_back({fmt("%.1f", r.distance_m())});
    cols[10].cells.push_back({r.status ? fmt("%.0f", r.status->stamp_s - r.status->last_event_s) : "-"});
    if (r.outside_move && wall_now_s - r.outside_move->wall_s <= options.note_for_s) {
      const auto& m = *r.outside_move;
      notes.push_back(name + ": " + describe(m) + ", " + fmt("%.0f", wall_now_s - m.wall_s) + " s ago");
    }
  }
  // Drop the least needed columns until the table fits the terminal.
  const auto table_width = [&] {
    std::size_t w = 0;
    for (const auto& c : cols) w += c.width() + 2;
    return w;
  };
  while (table_width() > options.width) {
    const auto least = std::max_element(cols.begin(), cols.end(), [](const Column& a, const Column& b) { return a.need < b.need; });
    if (least->need == 0) break;
    cols.erase(least);
  }
  const auto shown = [&](const char* header) {
    return std::any_of(cols.begin(), cols.end(), [&](const Column& c) { return c.header == header; });
  };
  std::string out = "\x1b[H\x1b[2J";   // home, clear: redraw in place
  out += "LOST team monitor   frames against " + (reference.empty() ? std::string("no reference yet") : reference) + "\n\n";
  std::string header;
  for (const auto& c : cols) header += c.header + std::string(c.width() + 2 - c.header.size(), ' ');
  out += header + "\n";
  for (std::size_t row = 0; row < view.robots().size(); ++row) {
    std::string line;
    for (const auto& c : cols) {
      const Cell& cell = c.cells[row];
      const std::string padded = cell.text + std::string(c.width() + 2 - cell.text.size(), ' ');
      line += cell.colour && options.colour ? "\x1b[" + std::string(cell.colour) + "m" + cell.text + "\x1b[0m" +
                                                  padded.substr(cell.text.size())
                                            : padded;
    }
    out += line + "\n";
  }
  out += "\n" + wrap(summary, "  ", options.width);
  if (shown("rot/deg") || shown("scale"))
    out += wrap({"rot/deg, scale: the robot's frame against ref's,", "from the Places both know"}, " ", options.width);
  if (shown("rej.agt"))
    out += wrap({"rej.agt: trails the robot's agent refused,", "rej.mon: its samples this monitor refused"}, " ",
                options.width);
  for (const auto& n : notes) out += (options.colour ? "\x1b[" + std::string(kYellow) + "m" + n + "\x1b[0m" : n) + "\n";
  return out;
}

}  // namespace lost::report

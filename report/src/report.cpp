#include "lost/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace lost::report {

namespace {
const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
const char* colour(std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }
// Places are marked apart from the robots' colours.
const char* kPlaceColours[] = {"#222222", "#b8860b", "#999999", "#00008b", "#8b0000"};
const char* place_colour(std::size_t i) { return kPlaceColours[i % (sizeof(kPlaceColours) / sizeof(kPlaceColours[0]))]; }

std::string fmt(double v, int decimals = 2) {
  char buf[64];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;   // no "-0" on an axis
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string robot_time_span(double seconds) {
  const auto minutes = static_cast<long long>(seconds / 60.0 + 0.5);
  if (minutes < 60) return std::to_string(minutes) + " min of robot time";
  return std::to_string(minutes / 60) + " h " + std::to_string(minutes % 60) + " min of robot time";
}

namespace {
std::string svg_open(double w, double h) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(w, 0) +
         "\" height=\"" + fmt(h, 0) + "\" viewBox=\"0 0 " + fmt(w, 0) + " " + fmt(h, 0) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// A label; `fill` colours it, `halo` draws a white outline under it so that it
// reads over walls and paths.
std::string text(double x, double y, const std::string& s, const char* anchor = "start", int size = 12,
                 const char* fill = nullptr, bool halo = false) {
  std::string out = "<text x=\"" + fmt(x, 1) + "\" y=\"" + fmt(y, 1) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
                    std::to_string(size) + "\"";
  if (fill) out += std::string(" fill=\"") + fill + "\"";
  if (halo) out += " stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"";
  return out + ">" + xml_escape(s) + "</text>\n";
}

// About how wide a label is drawn (sans-serif, average glyph): for layout.
double text_width(const std::string& s, int size = 12) { return 0.6 * size * static_cast<double>(s.size()); }

// The title and, under it, the line that states the run.
std::string heading(double width, const std::string& title, const std::string& run) {
  return text(width / 2, 22, title, "middle", 14) + text(width / 2, 40, run, "middle", 11, "#555");
}

std::string line(double x1, double y1, double x2, double y2, const char* stroke, double w = 1.0) {
  return "<line x1=\"" + fmt(x1, 1) + "\" y1=\"" + fmt(y1, 1) + "\" x2=\"" + fmt(x2, 1) + "\" y2=\"" + fmt(y2, 1) +
         "\" stroke=\"" + stroke + "\" stroke-width=\"" + fmt(w, 1) + "\"/>\n";
}

// A nice tick step for a span.
double tick_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10.0 * mag;
}

// A scale bar from (x, y): a round length of about a quarter of `span_px`.
std::string scale_bar(double x, double y, double px_per_m, double span_px) {
  const double target_m = span_px / 4.0 / px_per_m;
  const double mag = std::pow(10.0, std::floor(std::log10(std::max(target_m, 1e-9))));
  double metres = mag;
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag <= target_m) metres = m * mag;
  const double len = metres * px_per_m;
  return line(x, y, x + len, y, "black", 2) + line(x, y - 4, x, y + 4, "black") + line(x + len, y - 4, x + len, y + 4, "black") +
         text(x + len + 6, y + 4, fmt(metres, metres < 1 ? 1 : 0) + " m", "start", 11);
}
}  // namespace

RobotPalette::RobotPalette(std::vector<std::string> team) : names_(std::move(team)) {
  std::sort(names_.begin(), names_.end());
  names_.erase(std::unique(names_.begin(), names_.end()), names_.end());
}

const char* RobotPalette::colour(const std::string& robot) const {
  const auto it = std::lower_bound(names_.begin(), names_.end(), robot);
  if (it == names_.end() || *it != robot) return "#999999";
  return report::colour(static_cast<std::size_t>(it - names_.begin()));
}

TripRow trip_row(const std::string& robot, const core::TripRecord& trip, const core::EventSet& events) {
  return TripRow{robot, trip.index, events.name(trip.from), events.name(trip.to), trip.start, trip.end, trip.distance};
}

TeamStats team_stats(const std::vector<TripRow>& trips, const std::vector<RobotLife>& robots, double duration_s) {
  TeamStats s;
  s.total_trips = trips.size();
  s.trips_per_hour.assign(static_cast<std::size_t>(std::max(1.0, std::ceil(duration_s / 3600.0 - 1e-9))), 0);
  double sum = 0.0;
  std::map<std::string, std::size_t> count;
  for (const auto& t : trips) {
    sum += t.duration_s();
    if (!s.first_trip_s || t.end_s < *s.first_trip_s) s.first_trip_s = t.end_s;
    const auto hour = std::min(s.trips_per_hour.size() - 1, static_cast<std::size_t>(std::max(0.0, t.end_s) / 3600.0));
    ++s.trips_per_hour[hour];
    ++count[t.robot];
  }
  if (!trips.empty()) s.mean_trip_s = sum / static_cast<double>(trips.size());
  for (const auto& r : robots)
    s.per_robot.push_back(RobotStats{r.name, count[r.name], r.distance_m, std::max(0.0, r.end_s - r.start_s) / 60.0});
  // Table I in the figures' order (RobotPalette): by name, in every tool.
  std::stable_sort(s.per_robot.begin(), s.per_robot.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return s;
}

std::string table_i(const TeamStats& stats, std::optional<double> optimal_trip_s) {
  std::ostringstream out;
  std::size_t name_w = 8;
  for (const auto& r : stats.per_robot) name_w = std::max(name_w, r.name.size() + 2);
  auto row = [&](const std::string& name, const std::string& trips, const std::string& dist, const std::string& life) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-*s %8s %14s %16s\n", static_cast<int>(name_w), name.c_str(), trips.c_str(),
                  dist.c_str(), life.c_str());
    out << buf;
  };
  out << "TABLE I: number of trips per robot\n";
  row("robot", "trips", "distance (m)", "lifetime (min)");
  std::size_t trips = 0;
  double dist = 0.0, life = 0.0;
  for (const auto& r : stats.per_robot) {
    row(r.name, std::to_string(r.trips), fmt(r.distance_m, 0), fmt(r.lifetime_min, 1));
    trips += r.trips;
    dist += r.distance_m;
    life += r.lifetime_min;
  }
  row("total", std::to_string(trips), fmt(dist, 0), fmt(life, 1));
  if (stats.mean_trip_s) {
    const int m = static_cast<int>(*stats.mean_trip_s) / 60;
    out << "mean time between Places: " << fmt(*stats.mean_trip_s, 1) << " s (" << m << "m"
        << fmt(*stats.mean_trip_s - 60.0 * m, 0) << "s)\n";
  }
  if (stats.mean_trip_s && optimal_trip_s)
    out << "efficiency: " << fmt(100.0 * *optimal_trip_s / *stats.mean_trip_s, 1) << "% (optimal trip "
        << fmt(*optimal_trip_s, 1) << " s)\n";
  else
    out << "efficiency: n/a\n";
  return out.str();
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

std::vector<std::string> place_order(const std::string& start_event, const std::vector<std::string>& task) {
  std::vector<std::string> places;
  if (!start_event.empty()) places.push_back(start_event);   // empty: robots start knowing no Event
  for (const auto& e : task)
    if (std::find(places.begin(), places.end(), e) == places.end()) places.push_back(e);
  return places;
}

std::vector<std::vector<Visit>> visits_from_trips(const std::vector<std::string>& robots,
                                                  const std::vector<std::string>& places,
                                                  const std::vector<TripRow>& trips) {
  std::vector<std::vector<Visit>> visits(robots.size());
  for (const auto& t : trips) {
    const auto robot = static_cast<std::size_t>(std::find(robots.begin(), robots.end(), t.robot) - robots.begin());
    const auto place = static_cast<std::size_t>(std::find(places.begin(), places.end(), t.to) - places.begin());
    if (robot < robots.size() && place < places.size()) visits[robot].push_back(Visit{t.end_s, place});
  }
  return visits;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string events_svg(const RobotPalette& palette, const std::vector<std::vector<Visit>>& visits,
                       const std::vector<std::string>& places, double duration_s, const std::string& run) {
  const auto& robots = palette.names();
  double left = 60;
  for (const auto& r : robots) left = std::max(left, text_width(r) + 16);
  const double right = 30, top = 56, band = 60, width = 900;
  const double plot_bottom = top + band * static_cast<double>(std::max<std::size_t>(robots.size(), 1));
  const double height = plot_bottom + 70;
  const double plot_w = width - left - right;
  const double minutes = std::max(duration_s / 60.0, 1.0);
  std::string svg = svg_open(width, height);
  svg += heading(width, "Event times: visits to each Place (Figure 3)", run);
  const double step = tick_step(minutes, 10);
  for (double m = 0; m <= minutes + 1e-9; m += step) {
    const double x = left + plot_w * m / minutes;
    svg += line(x, top, x, plot_bottom, "#ddd");
    svg += text(x, plot_bottom + 16, fmt(m, 0), "middle");
  }
  svg += text(left + plot_w / 2, plot_bottom + 34, "robot time (min)", "middle");
  const double levels = static_cast<double>(std::max<std::size_t>(places.size(), 2) - 1);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double y0 = top + band * static_cast<double>(r);
    svg += "<rect x=\"" + fmt(left, 1) + "\" y=\"" + fmt(y0 + 4, 1) + "\" width=\"" + fmt(plot_w, 1) + "\" height=\"" +
           fmt(band - 8, 1) + "\" fill=\"none\" stroke=\"" + palette.colour(robots[r]) + "\"/>\n";
    svg += text(left - 8, y0 + band / 2 + 4, robots[r], "end", 12, palette.colour(robots[r]));
    std::string dots;
    for (const auto& v : r < visits.size() ? visits[r] : std::vector<Visit>{}) {
      const double x = left + plot_w * std::clamp(v.t_s / 60.0 / minutes, 0.0, 1.0);
      const double y = y0 + band - 12 - (band - 24) * static_cast<double>(v.place) / levels;   // first Place low
      dots += "<circle cx=\"" + fmt(x, 1) + "\" cy=\"" + fmt(y, 1) + "\" r=\"2.5\" fill=\"" + place_colour(v.place) + "\"/>\n";
    }
    svg += dots;
  }
  // The key: each Place's colour and height in a band.
  double x = left;
  svg += text(x, height - 10, "Place visited:", "start", 11);
  x += text_width("Place visited:", 11) + 12;
  for (std::size_t p = 0; p < places.size(); ++p) {
    svg += "<circle cx=\"" + fmt(x, 1) + "\" cy=\"" + fmt(height - 14, 1) + "\" r=\"4\" fill=\"" + place_colour(p) + "\"/>\n";
    svg += text(x + 8, height - 10, places[p], "start", 11);
    x += 8 + text_width(places[p], 11) + 20;
  }
  return svg + "</svg>\n";
}

namespace {
struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(const core::Vec2& p) {
    x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
  }
  bool empty() const { return x0 > x1; }
};
}  // namespace

std::string trails_svg(const RobotPalette& palette, const std::vector<std::vector<core::Vec2>>& crumbs, const std::string& run) {
  const auto& robots = palette.names();
  const std::size_t n = std::max<std::size_t>(robots.size(), 1);
  const std::size_t cols = std::min<std::size_t>(n, 4), rows = (n + cols - 1) / cols;
  const double panel = 300, gap = 20, top = 56, label = 20, under = 26;
  const double width = gap + static_cast<double>(cols) * (panel + gap);
  const double height = top + static_cast<double>(rows) * (label + panel + under) + 24;
  // One scale for every panel, so that the robots' trails compare by size.
  std::vector<Bounds> bounds(robots.size());
  double span = 1.0;
  for (std::size_t r = 0; r < robots.size() && r < crumbs.size(); ++r) {
    for (const auto& p : crumbs[r]) bounds[r].add(p);
    bounds[r].add({0.0, 0.0});   // the origin stays in view
    span = std::max({span, bounds[r].x1 - bounds[r].x0, bounds[r].y1 - bounds[r].y0});
  }
  const double scale = (panel - 20) / span;
  std::string svg = svg_open(width, height);
  svg += heading(width, "Crumbs in each robot's own localization space (Figure 4)", run);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double px = gap + static_cast<double>(r % cols) * (panel + gap);
    const double py = top + static_cast<double>(r / cols) * (label + panel + under) + label;
    svg += text(px + panel / 2, py - 6, robots[r], "middle", 12, palette.colour(robots[r]));
    svg += "<rect x=\"" + fmt(px, 1) + "\" y=\"" + fmt(py, 1) + "\" width=\"" + fmt(panel, 1) + "\" height=\"" +
           fmt(panel, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    svg += scale_bar(px, py + panel + 14, scale, panel);
    const auto& pts = r < crumbs.size() ? crumbs[r] : std::vector<core::Vec2>{};
    if (pts.empty()) {
      svg += text(px + panel / 2, py + panel / 2, "no crumbs", "middle", 11, "#555");
      continue;
    }
    const Bounds& b = bounds[r];   // centred in its panel
    const double cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    auto X = [&](double x) { return px + panel / 2 + (x - cx) * scale; };
    auto Y = [&](double y) { return py + panel / 2 - (y - cy) * scale; };
    std::string dots;
    for (const auto& p : pts)
      dots += "<circle cx=\"" + fmt(X(p.x()), 1) + "\" cy=\"" + fmt(Y(p.y()), 1) + "\" r=\"1\" fill=\"" +
              palette.colour(robots[r]) + "\"/>";
    svg += dots + "\n";
    svg += "<circle cx=\"" + fmt(X(0), 1) + "\" cy=\"" + fmt(Y(0), 1) + "\" r=\"4\" fill=\"none\" stroke=\"black\"/>\n";
  }
  svg += "<circle cx=\"" + fmt(gap + 4, 1) + "\" cy=\"" + fmt(height - 14, 1) + "\" r=\"4\" fill=\"none\" stroke=\"black\"/>\n";
  svg += text(gap + 14, height - 10, "the frame's origin: where the robot's odometry started; every panel at one scale",
              "start", 11);
  return svg + "</svg>\n";
}

std::string map_svg(const WallGrid& grid, const std::vector<MarkedPlace>& places, const RobotPalette& palette,
                    const std::vector<std::vector<core::Vec2>>& paths, const std::string& run) {
  const auto& robots = palette.names();
  const double size_x = grid.width * grid.resolution, size_y = grid.height * grid.resolution;
  const double width = 900, scale = width / std::max(size_x, 1e-6);
  // The key under the map: the scale, the Places, then the robots' colours
  // wrapped into as many rows as they need.
  const double key_x0 = 150, key_place = 9 + text_width("a Place and its Event's radius", 11) + 20;
  std::vector<core::Vec2> key_at;   // each robot's entry
  for (double x = key_x0 + key_place, row = 0; const auto& r : robots) {
    const double item = 20 + text_width(r, 11);
    if (x + item > width - 10) {
      x = key_x0;
      ++row;
    }
    key_at.push_back({x, row});
    x += item + 16;
  }
  const double key_rows = key_at.empty() ? 1 : key_at.back().y() + 1;
  const double top = 56, map_h = size_y * scale, height = top + map_h + 32 + 16 * key_rows;
  auto X = [&](double x) { return (x - grid.origin.x()) * scale; };
  auto Y = [&](double y) { return top + (size_y - (y - grid.origin.y())) * scale; };
  std::string svg = svg_open(width, height);
  svg += heading(width, "Map in ground truth with the team's paths", run);
  // Walls as horizontal runs of cells: one rect per run.
  std::string walls = "<g fill=\"#444\" shape-rendering=\"crispEdges\">";
  for (int row = 0; row < grid.height; ++row) {
    int col = 0;
    while (col < grid.width) {
      if (!grid.wall[static_cast<std::size_t>(row) * grid.width + col]) {
        ++col;
        continue;
      }
      const int start = col;
      while (col < grid.width && grid.wall[static_cast<std::size_t>(row) * grid.width + col]) ++col;
      const double x = grid.origin.x() + start * grid.resolution, y = grid.origin.y() + (row + 1) * grid.resolution;
      walls += "<rect x=\"" + fmt(X(x), 2) + "\" y=\"" + fmt(Y(y), 2) + "\" width=\"" +
               fmt((col - start) * grid.resolution * scale + 0.3, 2) + "\" height=\"" + fmt(grid.resolution * scale + 0.3, 2) +
               "\"/>";
    }
  }
  svg += walls + "</g>\n";
  for (std::size_t r = 0; r < paths.size() && r < robots.size(); ++r) {
    if (paths[r].size() < 2) continue;
    std::string pts;
    for (const auto& p : paths[r]) pts += fmt(X(p.x()), 1) + "," + fmt(Y(p.y()), 1) + " ";
    svg += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + palette.colour(robots[r]) +
           "\" stroke-width=\"1\" stroke-opacity=\"0.5\"/>\n";
  }
  for (const auto& p : places) {
    svg += "<circle cx=\"" + fmt(X(p.position.x()), 1) + "\" cy=\"" + fmt(Y(p.position.y()), 1) + "\" r=\"" +
           fmt(p.radius * scale, 1) + "\" fill=\"gold\" fill-opacity=\"0.6\" stroke=\"black\"/>\n";
    const double label_y = std::max(top + 12, Y(p.position.y()) - p.radius * scale - 4);
    svg += text(std::clamp(X(p.position.x()), text_width(p.event) / 2 + 2, width - text_width(p.event) / 2 - 2), label_y,
                p.event, "middle", 12, nullptr, true);
  }
  const double key_y = top + map_h + 24;
  svg += scale_bar(10, key_y - 4, scale, width / 2);
  svg += "<circle cx=\"" + fmt(key_x0, 1) + "\" cy=\"" + fmt(key_y - 4, 1) + "\" r=\"5\" fill=\"gold\" stroke=\"black\"/>\n";
  svg += text(key_x0 + 9, key_y, "a Place and its Event's radius", "start", 11);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double x = key_at[r].x(), y = key_y + 16 * key_at[r].y();
    svg += line(x, y - 4, x + 16, y - 4, palette.colour(robots[r]), 2);
    svg += text(x + 20, y, robots[r], "start", 11, palette.colour(robots[r]));
  }
  return svg + "</svg>\n";
}

std::string drift_svg(const RobotPalette& palette, const std::vector<std::vector<DriftSample>>& series,
                      const std::string& reference, const std::string& run) {
  const auto& robots = palette.names();
  double right = 40;
  for (const auto& r : robots) right = std::max(right, text_width(r) + 16);
  const double left = 70, top = 56, width = 900, height = 440, bottom = 70;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  double t1 = 60.0, lo = -1.0, hi = 1.0;
  for (const auto& s : series)
    for (const auto& d : s) {
      t1 = std::max(t1, d.t_s);
      lo = std::min(lo, d.rotation_deg);
      hi = std::max(hi, d.rotation_deg);
    }
  auto X = [&](double t) { return left + plot_w * t / t1; };
  auto Y = [&](double v) { return top + plot_h * (hi - v) / (hi - lo); };
  std::string svg = svg_open(width, height);
  svg += heading(width, reference.empty() ? "Frame rotation (no reference robot yet)" : "Frame rotation against " + reference,
                 run);
  svg += "<rect x=\"" + fmt(left, 1) + "\" y=\"" + fmt(top, 1) + "\" width=\"" + fmt(plot_w, 1) + "\" height=\"" +
         fmt(plot_h, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
  const double vstep = tick_step(hi - lo, 8);
  for (double v = std::ceil(lo / vstep) * vstep; v <= hi + 1e-9; v += vstep) {
    svg += line(left, Y(v), left + plot_w, Y(v), "#eee");
    svg += text(left - 6, Y(v) + 4, fmt(v, vstep < 1 ? 1 : 0), "end");
  }
  svg += "<text x=\"16\" y=\"" + fmt(top + plot_h / 2, 1) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
         fmt(top + plot_h / 2, 1) + ")\">rotation (degrees)</text>\n";
  const double tstep = tick_step(t1 / 60.0, 10);
  for (double m = 0; m * 60.0 <= t1 + 1e-9; m += tstep) svg += text(X(m * 60.0), top + plot_h + 18, fmt(m, 0), "middle");
  svg += text(left + plot_w / 2, top + plot_h + 36, "robot time (min)", "middle");
  // Each line's name at its end, moved apart where two ends meet.
  struct End {
    double y;
    std::string name;
  };
  std::vector<End> ends;
  std::vector<std::string> unfitted;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const bool has = r < series.size() && !series[r].empty();
    if (!has) {
      if (robots[r] != reference) unfitted.push_back(robots[r]);
      continue;
    }
    std::string pts;
    for (const auto& d : series[r]) pts += fmt(X(d.t_s), 1) + "," + fmt(Y(d.rotation_deg), 1) + " ";
    svg += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + palette.colour(robots[r]) + "\" stroke-width=\"1.5\"/>\n";
    ends.push_back({Y(series[r].back().rotation_deg) + 4, robots[r]});
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) { return a.y < b.y; });
  for (std::size_t k = 0; k < ends.size(); ++k)   // down from the top, 14 px apart ...
    ends[k].y = std::max(ends[k].y, k ? ends[k - 1].y + 14 : top + 12);
  for (std::size_t k = ends.size(); k-- > 0;)      // ... and up from the plot's bottom
    ends[k].y = std::min(ends[k].y, k + 1 < ends.size() ? ends[k + 1].y - 14 : top + plot_h);
  for (const auto& e : ends) svg += text(left + plot_w + 6, e.y, e.name, "start", 12, palette.colour(e.name));
  std::string note;
  if (!unfitted.empty()) {
    note = "no frame yet for ";
    for (std::size_t k = 0; k < unfitted.size(); ++k) note += (k ? ", " : "") + unfitted[k];
    note += reference.empty() ? " (no robot knows two Places yet)" : " (fewer than two Places in common with " + reference + ")";
  }
  if (!note.empty()) svg += text(left, height - 10, note, "start", 11, "#555");
  return svg + "</svg>\n";
}

}  // namespace lost::report

#include "lost/core/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace lost::core::report {

namespace {
const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
const char* colour(std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }

std::string fmt(double v, int decimals = 2) {
  char buf[64];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;   // no "-0" on an axis
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string svg_open(double w, double h) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(w, 0) +
         "\" height=\"" + fmt(h, 0) + "\" viewBox=\"0 0 " + fmt(w, 0) + " " + fmt(h, 0) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

std::string text(double x, double y, const std::string& s, const char* anchor = "start", int size = 12) {
  return "<text x=\"" + fmt(x, 1) + "\" y=\"" + fmt(y, 1) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
         std::to_string(size) + "\">" + xml_escape(s) + "</text>\n";
}

// A nice tick step for a span.
double tick_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10.0 * mag;
}
}  // namespace

TripRow trip_row(const std::string& robot, const TripRecord& trip, const EventSet& events) {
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

std::string events_svg(const std::vector<std::string>& robots, const std::vector<std::vector<Visit>>& visits,
                       const std::vector<std::string>& places, double duration_s) {
  const double left = 90, right = 30, top = 40, band = 60, width = 900;
  const double height = top + band * static_cast<double>(std::max<std::size_t>(robots.size(), 1)) + 50;
  const double plot_w = width - left - right;
  const double minutes = std::max(duration_s / 60.0, 1.0);
  std::string svg = svg_open(width, height);
  svg += text(width / 2, 22, "Event times: visits to each Place (Figure 3)", "middle", 14);
  const double step = tick_step(minutes, 10);
  for (double m = 0; m <= minutes + 1e-9; m += step) {
    const double x = left + plot_w * m / minutes;
    svg += "<line x1=\"" + fmt(x, 1) + "\" y1=\"" + fmt(top, 1) + "\" x2=\"" + fmt(x, 1) + "\" y2=\"" +
           fmt(height - 50, 1) + "\" stroke=\"#ddd\"/>\n";
    svg += text(x, height - 32, fmt(m, 0), "middle");
  }
  svg += text(left + plot_w / 2, height - 12, "time (min)", "middle");
  const double levels = static_cast<double>(std::max<std::size_t>(places.size(), 2) - 1);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double y0 = top + band * static_cast<double>(r);
    svg += "<rect x=\"" + fmt(left, 1) + "\" y=\"" + fmt(y0 + 4, 1) + "\" width=\"" + fmt(plot_w, 1) + "\" height=\"" +
           fmt(band - 8, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    svg += text(left - 8, y0 + band / 2 + 4, robots[r], "end");
    std::string dots;
    for (const auto& v : r < visits.size() ? visits[r] : std::vector<Visit>{}) {
      const double x = left + plot_w * std::clamp(v.t_s / 60.0 / minutes, 0.0, 1.0);
      const double y = y0 + band - 12 - (band - 24) * static_cast<double>(v.place) / levels;   // first Place low
      dots += "<circle cx=\"" + fmt(x, 1) + "\" cy=\"" + fmt(y, 1) + "\" r=\"2.5\" fill=\"" + colour(v.place) + "\"/>\n";
    }
    svg += dots;
  }
  for (std::size_t p = 0; p < places.size(); ++p) {
    const double x = left + 10 + 110 * static_cast<double>(p);
    svg += "<circle cx=\"" + fmt(x, 1) + "\" cy=\"" + fmt(height - 28 + 20, 1) + "\" r=\"4\" fill=\"" + colour(p) + "\"/>\n";
  }
  for (std::size_t p = 0; p < places.size(); ++p)
    svg += text(left + 18 + 110 * static_cast<double>(p), height - 4, places[p]);
  return svg + "</svg>\n";
}

namespace {
struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(const Vec2& p) {
    x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
  }
  bool empty() const { return x0 > x1; }
};
}  // namespace

std::string trails_svg(const std::vector<std::string>& robots, const std::vector<std::vector<Vec2>>& crumbs) {
  const std::size_t n = std::max<std::size_t>(robots.size(), 1);
  const std::size_t cols = std::min<std::size_t>(n, 4), rows = (n + cols - 1) / cols;
  const double panel = 300, gap = 20, top = 40;
  const double width = gap + static_cast<double>(cols) * (panel + gap);
  const double height = top + static_cast<double>(rows) * (panel + gap + 20);
  std::string svg = svg_open(width, height);
  svg += text(width / 2, 22, "Crumbs in each robot's own localization space (Figure 4)", "middle", 14);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double px = gap + static_cast<double>(r % cols) * (panel + gap);
    const double py = top + static_cast<double>(r / cols) * (panel + gap + 20) + 20;
    svg += text(px + panel / 2, py - 6, robots[r], "middle");
    svg += "<rect x=\"" + fmt(px, 1) + "\" y=\"" + fmt(py, 1) + "\" width=\"" + fmt(panel, 1) + "\" height=\"" +
           fmt(panel, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    Bounds b;
    const auto& pts = r < crumbs.size() ? crumbs[r] : std::vector<Vec2>{};
    for (const auto& p : pts) b.add(p);
    if (b.empty()) continue;
    const double span = std::max({b.x1 - b.x0, b.y1 - b.y0, 1.0});
    const double scale = (panel - 20) / span;
    auto X = [&](double x) { return px + 10 + (x - b.x0) * scale; };
    auto Y = [&](double y) { return py + panel - 10 - (y - b.y0) * scale; };
    // The frame's origin, where the robot started.
    svg += "<circle cx=\"" + fmt(X(0), 1) + "\" cy=\"" + fmt(Y(0), 1) + "\" r=\"4\" fill=\"none\" stroke=\"black\"/>\n";
    std::string dots;
    for (const auto& p : pts)
      dots += "<circle cx=\"" + fmt(X(p.x()), 1) + "\" cy=\"" + fmt(Y(p.y()), 1) + "\" r=\"1\" fill=\"" + colour(r) + "\"/>";
    svg += dots + "\n";
    svg += text(px + 4, py + panel - 4, fmt(span, 0) + " m across", "start", 10);
  }
  return svg + "</svg>\n";
}

std::string map_svg(const WallGrid& grid, const std::vector<MarkedPlace>& places, const std::vector<std::string>& robots,
                    const std::vector<std::vector<Vec2>>& paths) {
  const double size_x = grid.width * grid.resolution, size_y = grid.height * grid.resolution;
  const double scale = 900.0 / std::max(size_x, 1e-6);
  const double top = 30, width = 900, height = top + size_y * scale + 30;
  auto X = [&](double x) { return (x - grid.origin.x()) * scale; };
  auto Y = [&](double y) { return top + (size_y - (y - grid.origin.y())) * scale; };
  std::string svg = svg_open(width, height);
  svg += text(width / 2, 20, "Map in ground truth with the team's paths", "middle", 14);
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
  for (std::size_t r = 0; r < paths.size(); ++r) {
    if (paths[r].size() < 2) continue;
    std::string pts;
    for (const auto& p : paths[r]) pts += fmt(X(p.x()), 1) + "," + fmt(Y(p.y()), 1) + " ";
    svg += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour(r) +
           "\" stroke-width=\"1\" stroke-opacity=\"0.5\"/>\n";
  }
  for (const auto& p : places) {
    svg += "<circle cx=\"" + fmt(X(p.position.x()), 1) + "\" cy=\"" + fmt(Y(p.position.y()), 1) + "\" r=\"" +
           fmt(p.radius * scale, 1) + "\" fill=\"gold\" fill-opacity=\"0.6\" stroke=\"black\"/>\n";
    svg += text(X(p.position.x()), Y(p.position.y()) - p.radius * scale - 4, p.event, "middle");
  }
  for (std::size_t r = 0; r < robots.size(); ++r)
    svg += "<text x=\"" + fmt(10 + 90 * static_cast<double>(r), 1) + "\" y=\"" + fmt(height - 10, 1) + "\" fill=\"" +
           colour(r) + "\">" + xml_escape(robots[r]) + "</text>\n";
  return svg + "</svg>\n";
}

std::string drift_svg(const std::vector<std::string>& robots, const std::vector<std::vector<DriftSample>>& series,
                      const std::string& reference) {
  const double left = 70, right = 120, top = 40, width = 900, height = 420, bottom = 50;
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
  svg += text(width / 2, 22, "Frame rotation against " + reference + " (degrees)", "middle", 14);
  svg += "<rect x=\"" + fmt(left, 1) + "\" y=\"" + fmt(top, 1) + "\" width=\"" + fmt(plot_w, 1) + "\" height=\"" +
         fmt(plot_h, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
  const double vstep = tick_step(hi - lo, 8);
  for (double v = std::ceil(lo / vstep) * vstep; v <= hi + 1e-9; v += vstep) {
    svg += "<line x1=\"" + fmt(left, 1) + "\" y1=\"" + fmt(Y(v), 1) + "\" x2=\"" + fmt(left + plot_w, 1) + "\" y2=\"" +
           fmt(Y(v), 1) + "\" stroke=\"#eee\"/>\n";
    svg += text(left - 6, Y(v) + 4, fmt(v, 0), "end");
  }
  const double tstep = tick_step(t1 / 60.0, 10);
  for (double m = 0; m * 60.0 <= t1 + 1e-9; m += tstep) svg += text(X(m * 60.0), top + plot_h + 18, fmt(m, 0), "middle");
  svg += text(left + plot_w / 2, height - 10, "time (min)", "middle");
  for (std::size_t r = 0; r < series.size() && r < robots.size(); ++r) {
    if (series[r].empty()) continue;
    std::string pts;
    for (const auto& d : series[r]) pts += fmt(X(d.t_s), 1) + "," + fmt(Y(d.rotation_deg), 1) + " ";
    svg += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour(r) + "\" stroke-width=\"1.5\"/>\n";
    svg += "<text x=\"" + fmt(left + plot_w + 8, 1) + "\" y=\"" + fmt(top + 16 + 16 * static_cast<double>(r), 1) +
           "\" fill=\"" + colour(r) + "\">" + xml_escape(robots[r]) + "</text>\n";
  }
  return svg + "</svg>\n";
}

}  // namespace lost::core::report

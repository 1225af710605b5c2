#include "lost/monitor/csv.hpp"

#include "lost/monitor/validate.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lost::monitor {

namespace rep = lost::report;

std::optional<std::vector<std::string>> split_csv(std::string_view line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return out;
}

CsvFile read_csv(const std::filesystem::path& path, const std::string& expected_header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvFile file;
  std::size_t pos = 0, line_no = 0;
  const auto width = split_csv(expected_header)->size();
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      file.torn_tail = true;
      break;
    }
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    file.complete_bytes = pos;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != expected_header)
        throw std::runtime_error(path.string() + ": line 1: expected the header '" + expected_header + "'");
      file.header = *split_csv(line);
      continue;
    }
    auto fields = split_csv(line);
    if (!fields || fields->size() != width) {
      ++file.bad_lines;
      continue;
    }
    file.records.push_back(CsvRecord{line_no, std::move(*fields)});
  }
  if (line_no == 0 && !file.torn_tail && !text.empty()) file.torn_tail = true;
  return file;
}

namespace {
std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
std::optional<double> number(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}
std::optional<std::uint64_t> count(const std::string& s) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

std::string trip_line(const rep::TripRow& t) {
  return rep::csv_field(t.robot) + ',' + std::to_string(t.index) + ',' + rep::csv_field(t.from) + ',' +
         rep::csv_field(t.to) + ',' + num(t.start_s, 1) + ',' + num(t.end_s, 1) + ',' + num(t.duration_s(), 1) + ',' +
         num(t.distance_m, 2) + '\n';
}

std::optional<rep::TripRow> parse_trip(const std::vector<std::string>& f) {
  if (f.size() != 8) return std::nullopt;
  const auto index = count(f[1]);
  const auto start = number(f[4]), end = number(f[5]), distance = number(f[7]);
  if (!index || !start || !end || !distance || *index > 0xffffffffULL) return std::nullopt;
  rep::TripRow trip{f[0], static_cast<std::uint32_t>(*index), f[2], f[3], *start, *end, *distance};
  if (check_trip(trip)) return std::nullopt;   // a log on disk is as untrusted as the network
  return trip;
}

std::string status_line(const rep::StatusRow& s, double recv_s) {
  std::string places;
  for (const auto& p : s.places)
    places += (places.empty() ? "" : ";") + p.event + ' ' + num(p.location.x(), 3) + ' ' + num(p.location.y(), 3);
  return rep::csv_field(s.robot) + ',' + num(recv_s, 3) + ',' + num(s.stamp_s, 2) + ',' + rep::csv_field(s.state) + ',' +
         rep::csv_field(s.goal) + ',' + rep::csv_field(s.last_event) + ',' + num(s.last_event_s, 2) + ',' +
         std::to_string(s.trips) + ',' + num(s.distance_m, 2) + ',' + std::to_string(s.trails_sent) + ',' +
         std::to_string(s.rejected) + ',' +
         rep::csv_field(places) + '\n';
}

std::optional<rep::StatusRow> parse_status(const std::vector<std::string>& f) {
  if (f.size() != 12) return std::nullopt;
  rep::StatusRow s;
  s.robot = f[0];
  const auto stamp = number(f[2]), last_event_s = number(f[6]), distance = number(f[8]);
  const auto trips = count(f[7]), sent = count(f[9]), rejected = count(f[10]);
  if (!stamp || !last_event_s || !distance || !trips || !sent || !rejected) return std::nullopt;
  s.stamp_s = *stamp;
  s.started_s = *stamp;   // not logged: the first status read back bounds the life
  s.state = f[3];
  s.goal = f[4];
  s.last_event = f[5];
  s.last_event_s = *last_event_s;
  s.trips = *trips;
  s.distance_m = *distance;
  s.trails_sent = *sent;
  s.rejected = *rejected;
  std::size_t pos = 0;
  const std::string& places = f[11];
  while (pos < places.size()) {
    auto end = places.find(';', pos);
    if (end == std::string::npos) end = places.size();
    std::istringstream one(places.substr(pos, end - pos));
    std::string event, xs, ys, extra;
    if (!(one >> event >> xs >> ys) || (one >> extra)) return std::nullopt;
    const auto x = number(xs), y = number(ys);
    if (!x || !y || s.places.size() >= core::TrailLimits{}.max_places) return std::nullopt;
    s.places.push_back({event, {*x, *y}});
    pos = end + 1;
  }
  if (check_status(s, core::TrailLimits{})) return std::nullopt;
  return s;
}

std::string crumb_line(const CrumbRow& c) {
  return rep::csv_field(c.robot) + ',' + num(c.recv_s, 3) + ',' + num(c.stamp_s, 2) + ',' + rep::csv_field(c.event) +
         ',' + num(c.d, 1) + ',' + num(c.position.x(), 3) + ',' + num(c.position.y(), 3) + '\n';
}

std::optional<CrumbRow> parse_crumb(const std::vector<std::string>& f) {
  if (f.size() != 7) return std::nullopt;
  const auto recv = number(f[1]), stamp = number(f[2]), d = number(f[4]), x = number(f[5]), y = number(f[6]);
  if (!recv || !stamp || !d || !x || !y) return std::nullopt;
  return CrumbRow{f[0], *recv, *stamp, f[3], *d, {*x, *y}};
}

}  // namespace lost::monitor

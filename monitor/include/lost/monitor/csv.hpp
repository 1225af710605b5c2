#pragma once
// The monitor's CSV logs: one header line, one record per line, fields quoted
// only when needed (report::csv_field). Reading tolerates what a crash
// leaves behind: a last line without its newline is not a record.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lost/report/report.hpp"

namespace lost::monitor {

// Splits one CSV line (without its newline) into fields; nothing when a quote is unbalanced.
std::optional<std::vector<std::string>> split_csv(std::string_view line);

// A log file's complete records, each with its 1-based line number.
struct CsvRecord {
  std::size_t line;
  std::vector<std::string> fields;
};
struct CsvFile {
  std::vector<std::string> header;
  std::vector<CsvRecord> records;
  std::size_t bad_lines = 0;           // unparsable or of the wrong width, skipped
  std::size_t complete_bytes = 0;      // up to the end of the last complete line
  bool torn_tail = false;              // bytes after the last newline (a crash mid-write)
};
// Throws std::runtime_error naming the file when it cannot be read or its
// header is not `expected_header`.
CsvFile read_csv(const std::filesystem::path& path, const std::string& expected_header);

// The logs' columns.
inline constexpr const char* kTripsHeader = "robot,index,from,to,start_s,end_s,duration_s,distance_m";
inline constexpr const char* kCrumbsHeader = "robot,recv_s,stamp_s,event,d,x,y";
inline constexpr const char* kStatusHeader =
    "robot,recv_s,stamp_s,state,goal,last_event,last_event_s,trips,distance_m,trails_sent,rejected,places";

std::string trip_line(const report::TripRow& t);
std::optional<report::TripRow> parse_trip(const std::vector<std::string>& fields);

// Places in one field: "home 1.250 2.000;source 26.100 12.000".
std::string status_line(const report::StatusRow& s, double recv_s);
std::optional<report::StatusRow> parse_status(const std::vector<std::string>& fields);

struct CrumbRow {
  std::string robot;
  double recv_s = 0.0, stamp_s = 0.0;
  std::string event;
  double d = 0.0;
  core::Vec2 position{0.0, 0.0};   // in the sender's frame
};
std::string crumb_line(const CrumbRow& c);
std::optional<CrumbRow> parse_crumb(const std::vector<std::string>& fields);

}  // namespace lost::monitor

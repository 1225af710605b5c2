#pragma once
// The monitor's logs in its --out DIR.
//
//   trips.csv   one line per trip, keyed by (robot, index), written and
//               fsync'ed record by record: kill -9 loses no trip it had taken.
//   crumbs.csv  every crumb received; status.csv every status received. These
//               are buffered and flushed about once a second.
//
// Opening a log keeps what it already holds: a restarted monitor appends, and
// TripLog reloads its keys so that the trips DDS delivers again (transient-local
// history) are not written twice. A last line torn by a crash is cut off.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lost/report/report.hpp"
#include "lost/monitor/csv.hpp"

namespace lost::monitor {

// An append-only CSV file. Throws std::runtime_error naming the file on any
// I/O error, or when an existing file has another header.
class AppendFile {
 public:
  AppendFile(std::filesystem::path path, const std::string& header);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  const CsvFile& existing() const { return existing_; }   // what the file held when opened
  void append(const std::string& line);                    // buffered
  void flush(bool sync);                                   // write the buffer out; fsync when `sync`
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  CsvFile existing_;
  std::string buffer_;
};

class TripLog {
 public:
  enum class Outcome { written, duplicate, conflict };   // conflict: the key with other content

  explicit TripLog(const std::filesystem::path& path);
  // Appends the trip unless its key is already logged; a written trip is on disk when this returns.
  Outcome append(const report::TripRow& trip);
  const std::vector<report::TripRow>& trips() const { return trips_; }
  std::size_t reloaded() const { return reloaded_; }
  const std::filesystem::path& path() const { return file_.path(); }

 private:
  AppendFile file_;
  std::vector<report::TripRow> trips_;
  std::map<std::pair<std::string, std::uint32_t>, std::size_t> by_key_;
  std::size_t reloaded_ = 0;
};

}  // namespace lost::monitor

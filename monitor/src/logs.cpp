#include "lost/monitor/logs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace lost::monitor {

namespace {
[[noreturn]] void io_error(const std::filesystem::path& path, const char* what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}
void write_all(int fd, const std::string& data, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) io_error(path, "cannot write");
    done += static_cast<std::size_t>(n);
  }
}
}  // namespace

AppendFile::AppendFile(std::filesystem::path path, const std::string& header) : path_(std::move(path)) {
  const bool exists = std::filesystem::exists(path_);
  if (exists) existing_ = read_csv(path_, header);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) io_error(path_, "cannot open");
  if (exists && existing_.torn_tail && ::ftruncate(fd_, static_cast<off_t>(existing_.complete_bytes)) != 0)
    io_error(path_, "cannot cut the torn last line");
  if (::lseek(fd_, 0, SEEK_END) < 0) io_error(path_, "cannot seek");
  if (!exists || existing_.complete_bytes == 0) {
    write_all(fd_, header + "\n", path_);
    if (::fsync(fd_) != 0) io_error(path_, "cannot sync");
    // The new file's name must survive a crash too.
    const int dir = ::open(path_.parent_path().empty() ? "." : path_.parent_path().c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }
}

AppendFile::~AppendFile() {
  try {
    flush(false);
  } catch (...) {   // a destructor must not throw; the error was already reported by flush's callers
  }
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(const std::string& line) { buffer_ += line; }

void AppendFile::flush(bool sync) {
  if (!buffer_.empty()) {
    write_all(fd_, buffer_, path_);
    buffer_.clear();
  }
  if (sync && ::fdatasync(fd_) != 0) io_error(path_, "cannot sync");
}

TripLog::TripLog(const std::filesystem::path& path) : file_(path, kTripsHeader) {
  for (const auto& record : file_.existing().records) {
    auto trip = parse_trip(record.fields);
    if (!trip) continue;   // counted as a bad line by the report; the key stays free
    if (by_key_.emplace(std::make_pair(trip->robot, trip->index), trips_.size()).second) trips_.push_back(*trip);
  }
  reloaded_ = trips_.size();
}

TripLog::Outcome TripLog::append(const report::TripRow& trip) {
  const auto key = std::make_pair(trip.robot, trip.index);
  if (const auto it = by_key_.find(key); it != by_key_.end()) {
    const auto& old = trips_[it->second];
    // The log keeps 0.1 s and 1 cm: compare at that precision.
    const bool same = old.from == trip.from && old.to == trip.to && std::abs(old.start_s - trip.start_s) < 0.051 &&
                      std::abs(old.end_s - trip.end_s) < 0.051;
    return same ? Outcome::duplicate : Outcome::conflict;
  }
  file_.append(trip_line(trip));
  file_.flush(true);
  by_key_.emplace(key, trips_.size());
  trips_.push_back(trip);
  return Outcome::written;
}

}  // namespace lost::monitor

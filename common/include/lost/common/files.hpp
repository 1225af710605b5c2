#pragma once
// Whole-file output that a reader never sees half-written, and folders that
// one process at a time may write.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace lost::common {

// Writes `content` to `path` through a temporary name and a rename. Throws
// std::runtime_error naming the file on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Holds `dir`/LOCK (flock, exclusive) for its life, with the holder's pid
// written in it, so that two processes never interleave their logs in one
// folder. Creates `dir`. Throws FolderBusy naming the holder when another
// process has it, std::runtime_error when the folder cannot be made.
struct FolderBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};
class FolderLock {
 public:
  FolderLock(const std::filesystem::path& dir, const std::string& lock_name);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

}  // namespace lost::common

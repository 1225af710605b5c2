#include "lost/agent/trip_counter.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lost/common/files.hpp"

namespace lost::agent {

TripCounter::TripCounter(std::filesystem::path file) : file_(std::move(file)) {
  if (file_.empty() || !std::filesystem::exists(file_)) return;
  std::ifstream in(file_);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(file_.string() + ": cannot read the trip index");
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const auto r = std::from_chars(s.data(), s.data() + s.size(), next_);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw std::runtime_error(file_.string() + ": expected one trip index (a whole number), found '" + s + "'");
}

void TripCounter::advance() {
  ++next_;
  if (!file_.empty()) common::write_file_atomic(file_, std::to_string(next_) + "\n");
}

}  // namespace lost::agent

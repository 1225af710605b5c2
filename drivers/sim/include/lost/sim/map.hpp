#pragma once
// Occupancy maps in ROS map_server format (YAML + PGM), so a map made with ROS
// tools loads as it is.
//
// YAML keys (map_server's): image (path, relative to the YAML's folder),
// resolution (m/cell, > 0), origin ([x, y, yaw] of the lower-left pixel; yaw
// must be 0), negate (0 or 1, default 0), occupied_thresh (default 0.65),
// free_thresh (default 0.196), mode (trinary, the default, or scale: both read
// the same here). A cell whose occupancy is neither free nor occupied
// (unknown) is a wall to the simulator.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lost/core/expected.hpp"
#include "lost/core/geometry.hpp"

namespace lost::sim {

class OccupancyMap {
 public:
  OccupancyMap() = default;
  // cells[row * width + col], row 0 at the bottom (y = origin.y).
  OccupancyMap(int width, int height, double resolution, core::Vec2 origin, std::vector<std::uint8_t> occupied);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const core::Vec2& origin() const { return origin_; }
  bool occupied(int col, int row) const {
    return col < 0 || row < 0 || col >= width_ || row >= height_ || occupied_[index(col, row)] != 0;
  }
  bool occupied_at(const core::Vec2& p) const { return occupied(col_of(p.x()), row_of(p.y())); }
  // A multiply, not a division: every ray step, collision check and sight line asks.
  int col_of(double x) const { return static_cast<int>(std::floor((x - origin_.x()) * cells_per_m_)); }
  int row_of(double y) const { return static_cast<int>(std::floor((y - origin_.y()) * cells_per_m_)); }
  core::Vec2 center_of(int col, int row) const {
    return origin_ + core::Vec2{(col + 0.5) * resolution_, (row + 0.5) * resolution_};
  }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(col);
  }
  double size_x() const { return width_ * resolution_; }
  double size_y() const { return height_ * resolution_; }

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  double cells_per_m_ = 1.0 / resolution_;
  core::Vec2 origin_{0.0, 0.0};
  std::vector<std::uint8_t> occupied_;
};

// A file problem: which file, which field, what was expected.
struct FileError {
  std::string file;
  std::string field;   // empty when the whole file is at fault
  std::string message;
  std::string what() const { return file + (field.empty() ? "" : ": field '" + field + "'") + ": " + message; }
};

// A greyscale image, 8-bit after scaling from maxval. Row 0 is the top row, as in the file.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
};
// P5 (binary, 8 or 16 bits) or P2 (text) PGM; parse_pgm() reads one already
// in memory, `path` naming it in errors.
core::Expected<GreyImage, FileError> read_pgm(const std::filesystem::path& path);
core::Expected<GreyImage, FileError> parse_pgm(const std::string& bytes, const std::filesystem::path& path);

// What the loaders read at most: a YAML file users write, and a map's image.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxImageBytes = std::size_t{512} << 20;

core::Expected<OccupancyMap, FileError> load_map(const std::filesystem::path& yaml_path);

}  // namespace lost::sim

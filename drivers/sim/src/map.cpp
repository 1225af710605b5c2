#include "lost/sim/map.hpp"

#include "lost/sim/read_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <fstream>
#include <sstream>

namespace lost::sim {

using core::Error;
using core::Expected;

OccupancyMap::OccupancyMap(int width, int height, double resolution, core::Vec2 origin,
                           std::vector<std::uint8_t> occupied)
    : width_(width), height_(height), resolution_(resolution), cells_per_m_(1.0 / resolution), origin_(origin),
      occupied_(std::move(occupied)) {}

namespace {
Error<FileError> fail(const std::filesystem::path& file, std::string field, std::string message) {
  return Error<FileError>{FileError{file.string(), std::move(field), std::move(message)}, {}};
}

// Reads the next header token of a PGM, skipping whitespace and # comments.
bool next_token(std::istream& in, std::string& token) {
  token.clear();
  char c;
  while (in.get(c)) {
    if (c == '#') {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!token.empty()) return true;
      continue;
    }
    token.push_back(c);
  }
  return !token.empty();
}

bool parse_positive(const std::string& s, long max, long& out) {
  try {
    std::size_t used = 0;
    out = std::stol(s, &used);
    return used == s.size() && out > 0 && out <= max;
  } catch (...) {
    return false;
  }
}
}  // namespace

Expected<GreyImage, FileError> read_pgm(const std::filesystem::path& path) {
  const auto bytes = read_file(path, "a PGM image", kMaxImageBytes);
  if (!bytes) return bytes.error();
  return parse_pgm(*bytes, path);
}

Expected<GreyImage, FileError> parse_pgm(const std::string& bytes, const std::filesystem::path& path) {
  std::istringstream in(bytes);
  std::string magic, tw, th, tmax;
  if (!next_token(in, magic) || (magic != "P5" && magic != "P2"))
    return fail(path, "", "not a PGM image (expected P5 or P2 magic)");
  long width = 0, height = 0, maxval = 0;
  if (!next_token(in, tw) || !parse_positive(tw, 100'000, width)) return fail(path, "", "bad PGM width");
  if (!next_token(in, th) || !parse_positive(th, 100'000, height)) return fail(path, "", "bad PGM height");
  if (!next_token(in, tmax) || !parse_positive(tmax, 65535, maxval)) return fail(path, "", "bad PGM maxval");
  if (width * height > 200'000'000) return fail(path, "", "image too large");

  // The header alone must not size the buffers: a 20-byte file may claim
  // 200 M pixels. What is left of the file bounds what it can hold: P5 stores
  // one or two bytes a pixel, P2 at least a digit and a separator.
  const auto n = static_cast<std::size_t>(width * height);
  const std::size_t pixel_bytes = maxval > 255 ? 2 : 1;
  const auto header_end = in.tellg();
  const std::size_t left = header_end < 0 ? 0 : bytes.size() - static_cast<std::size_t>(header_end);
  if (magic == "P5" ? left < n * pixel_bytes : left + 1 < 2 * n) return fail(path, "", "truncated PGM pixel data");

  GreyImage img{static_cast<int>(width), static_cast<int>(height), {}};
  img.pixels.resize(n);
  if (magic == "P5") {
    std::vector<unsigned char> raw(n * pixel_bytes);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size()) return fail(path, "", "truncated PGM pixel data");
    for (std::size_t i = 0; i < n; ++i) {
      const long v = pixel_bytes == 2 ? (raw[2 * i] << 8) | raw[2 * i + 1] : raw[i];
      img.pixels[i] = static_cast<std::uint8_t>(std::min(v, maxval) * 255 / maxval);
    }
  } else {
    std::string tok;
    for (std::size_t i = 0; i < n; ++i) {
      long v = 0;
      if (!next_token(in, tok)) return fail(path, "", "truncated PGM pixel data");
      try {
        v = std::stol(tok);
      } catch (...) {
        return fail(path, "", "bad PGM pixel '" + tok + "'");
      }
      if (v < 0 || v > maxval) return fail(path, "", "PGM pixel out of range");
      img.pixels[i] = static_cast<std::uint8_t>(v * 255 / maxval);
    }
  }
  return img;
}

Expected<OccupancyMap, FileError> load_map(const std::filesystem::path& yaml_path) {
  const auto text = read_file(yaml_path, "a map file", kMaxYamlBytes);
  if (!text) return text.error();
  YAML::Node doc;
  try {
    doc = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return fail(yaml_path, "", std::string("not valid YAML: ") + e.what());
  }
  if (!doc.IsMap()) return fail(yaml_path, "", "expected a YAML mapping of map_server keys");
  static const char* known[] = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
  for (const auto& kv : doc) {
    if (!kv.first.IsScalar()) return fail(yaml_path, "", "a key that is not a name");
    const auto key = kv.first.Scalar();
    if (std::find(std::begin(known), std::end(known), key) == std::end(known))
      return fail(yaml_path, key, "unknown key");
  }

  auto number = [&](const char* field, double fallback, bool required, double& out) -> std::optional<Error<FileError>> {
    const YAML::Node n = doc[field];
    if (!n) {
      if (required) return fail(yaml_path, field, "missing");
      out = fallback;
      return std::nullopt;
    }
    try {
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      return fail(yaml_path, field, "expected a number");
    }
    if (!std::isfinite(out)) return fail(yaml_path, field, "expected a finite number");
    return std::nullopt;
  };

  if (!doc["image"] || !doc["image"].IsScalar()) return fail(yaml_path, "image", "missing (path of the PGM image)");
  double resolution = 0, negate = 0, occ = 0, fre = 0;
  if (auto e = number("resolution", 0.0, true, resolution)) return *e;
  if (!(resolution > 0.0 && resolution <= 10.0)) return fail(yaml_path, "resolution", "must be in (0, 10] m per cell");
  if (auto e = number("negate", 0.0, false, negate)) return *e;
  if (negate != 0.0 && negate != 1.0) return fail(yaml_path, "negate", "must be 0 or 1");
  if (auto e = number("occupied_thresh", 0.65, false, occ)) return *e;
  if (auto e = number("free_thresh", 0.196, false, fre)) return *e;
  if (!(occ > 0.0 && occ <= 1.0)) return fail(yaml_path, "occupied_thresh", "must be in (0, 1]");
  if (!(fre >= 0.0 && fre < occ)) return fail(yaml_path, "free_thresh", "must be in [0, occupied_thresh)");
  if (doc["mode"]) {
    const auto mode = doc["mode"].as<std::string>("");
    if (mode != "trinary" && mode != "scale") return fail(yaml_path, "mode", "must be trinary or scale (raw is not supported)");
  }
  const YAML::Node origin = doc["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) return fail(yaml_path, "origin", "expected [x, y, yaw]");
  double ox = 0, oy = 0, oyaw = 0;
  try {
    ox = origin[0].as<double>();
    oy = origin[1].as<double>();
    oyaw = origin[2].as<double>();
  } catch (const YAML::Exception&) {
    return fail(yaml_path, "origin", "expected three numbers [x, y, yaw]");
  }
  if (!std::isfinite(ox) || !std::isfinite(oy)) return fail(yaml_path, "origin", "expected finite numbers");
  if (oyaw != 0.0) return fail(yaml_path, "origin", "a yaw other than 0 is not supported");

  std::filesystem::path image = doc["image"].as<std::string>();
  if (image.is_relative()) image = yaml_path.parent_path() / image;
  auto img = read_pgm(image);
  if (!img) {
    auto err = img.error();
    err.code.message = "image '" + image.string() + "': " + err.code.message;
    err.code.file = yaml_path.string();
    err.code.field = "image";
    return err;
  }
  const GreyImage& g = img.value();
  std::vector<std::uint8_t> occupied(g.pixels.size());
  for (int row = 0; row < g.height; ++row) {
    for (int col = 0; col < g.width; ++col) {
      const double value = g.pixels[static_cast<std::size_t>(row) * g.width + col];
      const double p = negate == 0.0 ? (255.0 - value) / 255.0 : value / 255.0;
      const bool free_cell = p < fre;
      // Image row 0 is the top; map row 0 is the bottom.
      occupied[static_cast<std::size_t>(g.height - 1 - row) * g.width + col] = free_cell ? 0 : 1;
    }
  }
  return OccupancyMap(g.width, g.height, resolution, core::Vec2{ox, oy}, std::move(occupied));
}

}  // namespace lost::sim

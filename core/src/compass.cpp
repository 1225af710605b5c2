#include "lost/core/compass.hpp"

#include <cmath>
#include <numbers>

namespace lost::core {

namespace {
constexpr double kQuarter = std::numbers::pi / 2.0;
constexpr double kGapM = 0.3;   // neighbouring returns further apart than this are not one wall
constexpr int kMinPoints = 5;

// `a` reduced to [-pi/4, pi/4]: walls a quarter turn apart are one direction.
double quarter_wrap(double a) { return a - kQuarter * std::round(a / kQuarter); }
}  // namespace

void WallCompass::pieces_of(const ScanView& scan, std::vector<Piece>& out) {
  out.clear();
  const std::size_t n = scan.ranges.size();
  if (cos_.size() != n || table_min_ != scan.angle_min || table_inc_ != scan.angle_increment) {
    cos_.resize(n);
    sin_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
      cos_[i] = std::cos(a);
      sin_[i] = std::sin(a);
    }
    table_min_ = scan.angle_min;
    table_inc_ = scan.angle_increment;
  }
  const double far = scan.range_max - 0.05;   // no return
  auto valid = [&](std::size_t i) {
    const double r = scan.ranges[i];
    return std::isfinite(r) && r > 0.05 && r < far;
  };
  auto point = [&](std::size_t i) { return Vec2{scan.ranges[i] * cos_[i], scan.ranges[i] * sin_[i]}; };

  std::size_t i = 0;
  while (i < n) {
    if (!valid(i)) {
      ++i;
      continue;
    }
    // Grow a piece from beam i until it is segment_m long, the returns break off, or the scan ends.
    const Vec2 first = point(i);
    Vec2 prev = first, sum{0.0, 0.0};
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    int count = 0;
    std::size_t j = i;
    for (; j < n && valid(j); ++j) {
      const Vec2 p = point(j);
      if (count > 0 && (p - prev).norm() > kGapM) break;
      sum += p;
      sxx += p.x() * p.x();
      syy += p.y() * p.y();
      sxy += p.x() * p.y();
      ++count;
      prev = p;
      if ((p - first).norm() >= p_.segment_m) {
        ++j;
        break;
      }
    }
    const double length = (prev - first).norm();
    if (count >= kMinPoints && length >= p_.segment_m) {
      const Vec2 mean = sum / count;
      const double cxx = sxx / count - mean.x() * mean.x();
      const double cyy = syy / count - mean.y() * mean.y();
      const double cxy = sxy / count - mean.x() * mean.y();
      // The covariance's smaller eigenvalue is the mean squared distance off the best line.
      const double half_diff = 0.5 * (cxx - cyy);
      const double off = 0.5 * (cxx + cyy) - std::sqrt(half_diff * half_diff + cxy * cxy);
      if (std::sqrt(std::max(off, 0.0)) <= p_.max_residual_m)
        out.push_back(Piece{0.5 * std::atan2(2.0 * cxy, cxx - cyy), length});
    }
    i = std::max(j, i + 1);
  }
}

std::optional<double> WallCompass::agreeing_error(double heading, double direction) const {
  double all = 0.0, length = 0.0, weighted = 0.0, squared = 0.0;
  for (const Piece& piece : pieces_) {
    all += piece.length;
    const double d = quarter_wrap(heading + piece.angle - direction);
    if (std::abs(d) >= p_.window_rad) continue;
    length += piece.length;
    weighted += d * piece.length;
    squared += d * d * piece.length;
  }
  if (length < p_.min_wall_m || length < p_.min_share * all) return std::nullopt;
  const double mean = weighted / length;
  if (squared / length - mean * mean > p_.max_spread_rad * p_.max_spread_rad) return std::nullopt;
  return mean;
}

std::optional<double> WallCompass::fix(const ScanView& scan, double heading, double now) {
  if (!p_.enabled || scan.ranges.empty() || now < next_fix_) return std::nullopt;
  next_fix_ = now + p_.period_s;
  pieces_of(scan, pieces_);

  if (!direction_) {
    // The direction, to a degree, with the most straight wall within the window of it; noted
    // where its walls agree, at their mean.
    double best_length = 0.0, best = 0.0;
    constexpr int kBins = 90;
    for (int b = 0; b < kBins; ++b) {
      const double c = kQuarter * b / kBins;
      double length = 0.0;
      for (const Piece& piece : pieces_)
        if (std::abs(quarter_wrap(heading + piece.angle - c)) < p_.window_rad) length += piece.length;
      if (length > best_length) {
        best_length = length;
        best = c;
      }
    }
    const auto error = agreeing_error(heading, best);
    if (!error) return std::nullopt;
    double noted = best + *error;
    noted -= kQuarter * std::floor(noted / kQuarter);
    direction_ = noted;
    return std::nullopt;
  }

  const auto error = agreeing_error(heading, *direction_);
  if (!error) return std::nullopt;
  return -p_.gain * *error;
}

double WallCompass::step(const ScanView& scan, double heading, double turn_rate, double now, double dt) {
  double correction = -rate_ * dt;
  if (std::abs(turn_rate) > p_.max_turn_rad_s) return correction;
  if (const auto f = fix(scan, heading + correction, now)) {
    correction += *f;
    if (p_.rate_window_s > 0.0) rate_ -= *f / p_.rate_window_s;
  }
  return correction;
}

}  // namespace lost::core

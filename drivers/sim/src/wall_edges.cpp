#include "lost/sim/wall_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lost/sim/rough_angles.hpp"

namespace lost::sim {

namespace {
constexpr double kSpanSlack = 1e-4;   // rad: above twice rough_atan2's error
constexpr double kPi = std::numbers::pi;
// The occlusion test costs about what casting a few edges does, so a bucket
// of fewer edges is cast without it. 4, 8 and 12 were alike on the office and
// the three SLAM maps; testing every bucket cost the office 10%.
constexpr std::uint32_t kOcclusionTestFrom = 8;

// Each free cell's 4-connected component, numbered from 1; 0 for walls.
std::vector<std::uint32_t> label_rooms(const OccupancyMap& map) {
  const int w = map.width(), h = map.height();
  std::vector<std::uint32_t> rooms(static_cast<std::size_t>(w) * h, 0u);
  const auto at = [&](int c, int r) -> std::uint32_t& { return rooms[map.index(c, r)]; };
  std::uint32_t next = 0;
  std::vector<std::pair<int, int>> todo;
  for (int r0 = 0; r0 < h; ++r0)
    for (int c0 = 0; c0 < w; ++c0) {
      if (map.occupied(c0, r0) || at(c0, r0) != 0) continue;
      at(c0, r0) = ++next;
      todo.push_back({c0, r0});
      while (!todo.empty()) {
        const auto [c, r] = todo.back();
        todo.pop_back();
        for (const auto& [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          if (map.occupied(c + dc, r + dr) || at(c + dc, r + dr) != 0) continue;
          at(c + dc, r + dr) = next;
          todo.push_back({c + dc, r + dr});
        }
      }
    }
  return rooms;
}
}  // namespace

using core::Vec2;

WallEdges::WallEdges(const OccupancyMap& map, double bucket_m)
    : origin_(map.origin()), bucket_(bucket_m), map_(&map), rooms_(label_rooms(map)) {
  const int w = map.width(), h = map.height();
  const double res = map.resolution();
  const Vec2 o = map.origin();
  const auto room_of = [&](int c, int r) { return rooms_[map.index(c, r)]; };
  // Horizontal edges lie between rows r-1 and r; vertical ones between columns c-1 and c.
  for (int r = 0; r <= h; ++r) {
    for (int c = 0; c < w;) {
      const bool below = map.occupied(c, r - 1), above = map.occupied(c, r);
      if (below == above) { ++c; continue; }
      const int start = c;
      while (c < w && map.occupied(c, r - 1) == below && map.occupied(c, r) == above) ++c;
      edges_.push_back(Edge{o.y() + r * res, o.x() + start * res, o.x() + c * res, 0,
                            below ? room_of(start, r) : room_of(start, r - 1), true, below});
    }
  }
  for (int c = 0; c <= w; ++c) {
    for (int r = 0; r < h;) {
      const bool left = map.occupied(c - 1, r), right = map.occupied(c, r);
      if (left == right) { ++r; continue; }
      const int start = r;
      while (r < h && map.occupied(c - 1, r) == left && map.occupied(c, r) == right) ++r;
      edges_.push_back(Edge{o.x() + c * res, o.y() + start * res, o.y() + r * res, 0,
                            left ? room_of(c, start) : room_of(c - 1, start), false, left});
    }
  }
  w_ = std::max(1, static_cast<int>(std::ceil(map.size_x() / bucket_)) + 1);
  h_ = std::max(1, static_cast<int>(std::ceil(map.size_y() / bucket_)) + 1);
  const auto extent = [](const Edge& e) {
    return e.horizontal ? Box{e.from, e.fixed, e.to, e.fixed} : Box{e.fixed, e.from, e.fixed, e.to};
  };
  // The edges that cross more than one bucket first: only they need telling apart in cast().
  const auto crosses = [&](const Edge& e) {
    const Box x = extent(e);
    return bucket_x(x.x0) != bucket_x(x.x1) || bucket_y(x.y0) != bucket_y(x.y1);
  };
  shared_ = static_cast<std::uint32_t>(
      std::stable_partition(edges_.begin(), edges_.end(), crosses) - edges_.begin());
  std::vector<std::vector<Edge>> buckets(static_cast<std::size_t>(w_) * h_);
  boxes_.assign(buckets.size(), Box{INFINITY, INFINITY, -INFINITY, -INFINITY});
  for (std::uint32_t i = 0; i < edges_.size(); ++i) {
    edges_[i].id = i;
    const auto [x0, y0, x1, y1] = extent(edges_[i]);
    for (int by = bucket_y(y0); by <= bucket_y(y1); ++by)
      for (int bx = bucket_x(x0); bx <= bucket_x(x1); ++bx) {
        const std::size_t b = static_cast<std::size_t>(by) * w_ + bx;
        buckets[b].push_back(edges_[i]);
        // The part of the edge inside this bucket's square (closed: an end on a side counts for both).
        const double sx0 = o.x() + bx * bucket_, sy0 = o.y() + by * bucket_;
        Box& box = boxes_[b];
        box = Box{std::min(box.x0, std::max(x0, sx0)), std::min(box.y0, std::max(y0, sy0)),
                  std::max(box.x1, std::min(x1, sx0 + bucket_)), std::max(box.y1, std::min(y1, sy0 + bucket_))};
      }
  }
  first_.reserve(buckets.size() + 1);
  for (const auto& bucket : buckets) {
    first_.push_back(static_cast<std::uint32_t>(binned_.size()));
    binned_.insert(binned_.end(), bucket.begin(), bucket.end());
  }
  first_.push_back(static_cast<std::uint32_t>(binned_.size()));
}

std::uint32_t WallEdges::room_at(const Vec2& p) const {
  const int c = map_->col_of(p.x()), r = map_->row_of(p.y());
  return map_->occupied(c, r) ? 0 : rooms_[map_->index(c, r)];   // off the map is wall
}

int WallEdges::bucket_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / bucket_)), 0, w_ - 1);
}
int WallEdges::bucket_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / bucket_)), 0, h_ - 1);
}

double WallEdges::length_m() const {
  double sum = 0.0;
  for (const Edge& e : edges_) sum += e.to - e.from;
  return sum;
}

void WallEdges::cast(const Vec2& origin, double heading, double range_max, double angle_min, double increment,
                     int beams, const Vec2* dirs, float* ranges, Culling culling) const {
  const double facing = core::wrap_angle(heading);
  const Fan fan(angle_min, increment, beams);
  if (culling == Culling::none) {
    for (const Edge& e : edges_) cast_edge(e, origin, facing, range_max, fan, dirs, ranges);
    return;
  }
  // An edge crossing several buckets is cast once, from the first of them not skipped.
  thread_local std::vector<std::uint32_t> cast_in;   // scans may run on several threads at once
  thread_local std::uint32_t scan = 0;
  if (++scan == 0) {
    std::fill(cast_in.begin(), cast_in.end(), 0u);
    scan = 1;
  }
  if (cast_in.size() < shared_) cast_in.resize(shared_, 0u);
  const int bx0 = bucket_x(origin.x() - range_max), bx1 = bucket_x(origin.x() + range_max);
  const int by0 = bucket_y(origin.y() - range_max), by1 = bucket_y(origin.y() + range_max);
  const int ox = bucket_x(origin.x()), oy = bucket_y(origin.y());
  const int rings = std::max({ox - bx0, bx1 - ox, oy - by0, by1 - oy});
  // A field of view of at most 180 degrees sees nothing behind the line
  // across its middle: no rough angles needed for that half of the buckets.
  const double half_fov = 0.5 * (beams - 1) * increment;
  const bool half_plane = half_fov <= 0.5 * kPi;
  const Vec2 middle{std::cos(heading + angle_min + half_fov), std::sin(heading + angle_min + half_fov)};
  const auto behind = [&](const Box& box) {
    const double fx = middle.x(), fy = middle.y();
    const double ax = box.x0 - origin.x(), bx = box.x1 - origin.x(), ay = box.y0 - origin.y(), by = box.y1 - origin.y();
    return std::max(ax * fx, bx * fx) + std::max(ay * fy, by * fy) < -1e-9;   // the box's most forward corner
  };
  // In a wall cell (a body pressed into one) every edge may be met.
  const std::uint32_t here = room_at(origin);
  const auto visit = [&](int bx, int by) {
    const std::size_t b = static_cast<std::size_t>(by) * w_ + bx;
    if (first_[b] == first_[b + 1]) return;
    const Box& box = boxes_[b];
    if (half_plane && behind(box)) return;
    const double dx = std::max({box.x0 - origin.x(), 0.0, origin.x() - box.x1});
    const double dy = std::max({box.y0 - origin.y(), 0.0, origin.y() - box.y1});
    const double dist = std::sqrt(dx * dx + dy * dy);
    if (dist > range_max) return;
    // Every hit in the box is at least dist away, and a beam is lowered only by
    // a hit nearer than its range: beyond the longest range among the beams
    // that can reach the box, no edge of it can lower anything.
    double reach = range_max;
    if (first_[b + 1] - first_[b] >= kOcclusionTestFrom) {
      const double longest = longest_range_into(box, dist, origin, facing, fan, ranges);
      if (longest < dist - 1e-6) return;
      reach = std::min(range_max, longest + 1e-6);
    }
    for (std::uint32_t k = first_[b]; k < first_[b + 1]; ++k) {
      const Edge& e = binned_[k];
      if (here != 0 && e.room != here) continue;
      if (e.id >= shared_) {
        cast_edge(e, origin, facing, reach, fan, dirs, ranges);
      } else if (cast_in[e.id] != scan) {   // cast whole, once: reach says nothing of its parts elsewhere
        cast_in[e.id] = scan;
        cast_edge(e, origin, facing, range_max, fan, dirs, ranges);
      }
    }
  };
  // Near buckets first: their walls are what hides the far ones.
  for (int ring = 0; ring <= rings; ++ring) {
    for (int by = std::max(oy - ring, by0); by <= std::min(oy + ring, by1); ++by) {
      if (by == oy - ring || by == oy + ring) {
        for (int bx = std::max(ox - ring, bx0); bx <= std::min(ox + ring, bx1); ++bx) visit(bx, by);
      } else {
        if (ox - ring >= bx0) visit(ox - ring, by);
        if (ring > 0 && ox + ring <= bx1) visit(ox + ring, by);
      }
    }
  }
}

inline WallEdges::Fan::Span WallEdges::Fan::between(double a0, double a1) const {
  if (a1 < fov_lo || a0 > fov_hi) return {};
  return {std::max(0, static_cast<int>(std::ceil((std::max(a0, fov_lo) - angle_min) * per_rad - 1e-9))),
          std::min(beams - 1, static_cast<int>(std::floor((std::min(a1, fov_hi) - angle_min) * per_rad + 1e-9)))};
}

double WallEdges::longest_range_into(const Box& box, double dist, const Vec2& origin, double facing, const Fan& fan,
                                     const float* ranges) const {
  constexpr double kAny = INFINITY;
  if (dist < 0.5 * bucket_) return kAny;   // around the origin the box's angles say little
  // The origin is outside the box, so its corners bound the bearings it subtends.
  const double cb = rough_atan2(0.5 * (box.y0 + box.y1) - origin.y(), 0.5 * (box.x0 + box.x1) - origin.x());
  double lo = 0.0, hi = 0.0;
  for (const double x : {box.x0, box.x1})
    for (const double y : {box.y0, box.y1}) {
      const double a = rough_wrap(rough_atan2(y - origin.y(), x - origin.x()) - cb);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  const double centre = rough_wrap(cb - facing);
  const double a0 = centre + lo - kSpanSlack, a1 = centre + hi + kSpanSlack;
  if (a0 < -kPi || a1 > kPi) return kAny;   // across the back: an edge's own interval may wrap the other way
  const Fan::Span span = fan.between(a0, a1);
  float longest = -INFINITY;   // no beam reaches the box: -infinity, so it is skipped
  for (int i = span.first; i <= span.last; ++i) longest = std::max(longest, ranges[i]);
  return longest;
}

void WallEdges::cast_edge(const Edge& e, const Vec2& origin, double facing, double reach, const Fan& fan,
                           const Vec2* dirs, float* ranges) const {
  // Seen only from its free side, and only if within reach.
  const double across = e.fixed - (e.horizontal ? origin.y() : origin.x());
  if ((across < 0.0) != e.faces_positive || across == 0.0 || std::abs(across) > reach) return;
  const double along = e.horizontal ? origin.x() : origin.y();
  const double near = std::clamp(along, e.from, e.to) - along;
  if (near * near + across * across > reach * reach) return;
  // The beams the edge subtends.
  auto bearing = [&](double s) {
    return e.horizontal ? rough_atan2(across, s - along) : rough_atan2(s - along, across);
  };
  // Wrap the interval's centre, not an end, so an interval straddling
  // +-180 degrees keeps the part inside the field of view.
  const double b0 = bearing(e.from);
  const double spread = rough_wrap(bearing(e.to) - b0);
  const double half = 0.5 * std::abs(spread) + kSpanSlack;
  const double centre = rough_wrap(b0 + 0.5 * spread - facing);
  const double a0 = centre - half, a1 = centre + half;
  const auto cast_beams = [&](const Fan::Span span) {
    for (int i = span.first; i <= span.last; ++i) {
      const double d_across = e.horizontal ? dirs[i].y() : dirs[i].x();
      if (d_across * across <= 0.0) continue;
      const double t = across / d_across;
      if (t >= ranges[i]) continue;
      const double hit = along + t * (e.horizontal ? dirs[i].x() : dirs[i].y());
      if (hit >= e.from - 1e-9 && hit <= e.to + 1e-9) ranges[i] = static_cast<float>(t);
    }
  };
  cast_beams(fan.between(a0, a1));
  // An edge behind a wide laser's back: its beams past +-180 degrees are at the fan's other end.
  if (a1 > kPi) cast_beams(fan.between(a0 - 2.0 * kPi, a1 - 2.0 * kPi));
  if (a0 < -kPi) cast_beams(fan.between(a0 + 2.0 * kPi, a1 + 2.0 * kPi));
}

}  // namespace lost::sim

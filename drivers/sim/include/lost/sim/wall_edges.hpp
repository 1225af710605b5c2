#pragma once
// A map's walls for laser casting: the boundaries between free and wall cells
// as axis-aligned edges, each facing its free side and merged into maximal
// runs, listed in a grid of square buckets that they cross.
//
// cast() lowers each beam's range to its nearest hit. It visits the buckets in
// rings outward from the scan's origin and skips a bucket whole when the box
// around its edges' parts lies outside the field of view, or when every beam
// that could reach the box already stops nearer than the box. On a SLAM map
// most edges within range are noise and clutter behind a nearer wall, and this
// test costs five rough angles per bucket instead of two per edge. A skipped
// bucket holds nothing that could lower a range, so the ranges are the same to
// the bit as when every edge is cast (Culling::none, kept for the tests that
// hold the two equal).
//
// A beam crosses cells through their sides, so it meets a wall first on an
// edge whose free side lies in the room it started in (the 4-connected free
// cells around the origin): the edges of a SLAM map's pockets of free noise
// inside walls and unknown space are never cast from the floor.
//
// Call order: construct once per map, which must outlive it; cast() is const
// and may run on several threads at once.

#include <cstdint>
#include <vector>

#include "lost/core/geometry.hpp"
#include "lost/sim/map.hpp"

namespace lost::sim {

class WallEdges {
 public:
  enum class Culling { buckets, none };

  // 1.5 m buckets made Willow 5% faster and 100 robots on campus 4% slower.
  explicit WallEdges(const OccupancyMap& map, double bucket_m = 2.0);

  // Beam i points along dirs[i] (unit), at angle_min + i * increment from
  // heading; ranges[i] comes in as the beam's reach (range_max or nearer) and
  // leaves as the nearer of that and the first wall it meets.
  void cast(const core::Vec2& origin, double heading, double range_max, double angle_min, double increment, int beams,
            const core::Vec2* dirs, float* ranges, Culling culling = Culling::buckets) const;

  std::size_t edges() const { return edges_.size(); }
  double length_m() const;   // of all edges

 private:
  struct Edge {
    double fixed;         // y of a horizontal edge, x of a vertical one
    double from, to;      // extent along the other axis
    std::uint32_t id;     // in edges_
    std::uint32_t room;   // of the free cells on its free side
    bool horizontal;
    bool faces_positive;  // free side toward +y (horizontal) or +x (vertical)
  };
  struct Box {
    double x0, y0, x1, y1;
  };
  // The scan's beams, as cast() was given them.
  struct Fan {
    Fan(double angle_min_rad, double increment_rad, int count)
        : angle_min(angle_min_rad), per_rad(1.0 / increment_rad), beams(count),
          fov_lo(angle_min - 1e-9), fov_hi(angle_min + (beams - 1) * increment_rad + 1e-9) {}
    double angle_min;
    double per_rad;   // 1 / increment: a multiply where each edge would pay two divisions
    int beams;
    double fov_lo, fov_hi;   // the first and last beams' bearings, widened by a rounding's worth
    struct Span {
      int first = 0, last = -1;   // empty when first > last
    };
    // The beams whose bearings (from the facing) lie in [a0, a1].
    Span between(double a0, double a1) const;
  };
  int bucket_x(double x) const;
  int bucket_y(double y) const;
  // The longest range among the beams that can reach box (dist away): -inf
  // when none can, +inf when the box is too near or too wide to tell.
  double longest_range_into(const Box& box, double dist, const core::Vec2& origin, double facing, const Fan& fan,
                            const float* ranges) const;
  // Lowers the ranges of the beams that meet e nearer than reach.
  void cast_edge(const Edge& e, const core::Vec2& origin, double facing, double reach, const Fan& fan,
                 const core::Vec2* dirs, float* ranges) const;

  core::Vec2 origin_;
  double bucket_;
  int w_ = 1, h_ = 1;
  std::vector<Edge> edges_;           // those crossing more than one bucket first
  std::uint32_t shared_ = 0;          // how many cross more than one
  // Bucket by bucket, copies of the edges crossing it, so a bucket's edges are
  // read in one sweep of memory.
  std::vector<Edge> binned_;
  std::vector<std::uint32_t> first_;  // bucket b's are binned_[first_[b], first_[b + 1])
  std::vector<Box> boxes_;            // bucket b's edges' parts inside its square, boxed
  const OccupancyMap* map_;
  // Each cell's room (its 4-connected component of free cells, from 1), 0 for walls.
  std::vector<std::uint32_t> rooms_;
  std::uint32_t room_at(const core::Vec2& p) const;   // 0 in a wall or off the map
};

}  // namespace lost::sim

#pragma once
// TrailReader: how a robot reads the Trail for its goal (II-D), with memory.
// The host calls, each control step:
//
//   std::optional<Hint> hint = reader.read(trail, goal, position, now, &sight);
//   ... and reader.new_goal() whenever the goal changes.
//
// II-D's rule is the lowest-d crumb within r. Alone, it can pick a crumb the
// robot has already passed, where the trail ends (decayed) or turns away:
// steering to the best crumb left in reach would then climb d, away from the
// goal. So the reader remembers the lowest d the robot has reached (come
// within reach_radius_m of) and gives a hint only if it is lower still. The
// memory clears on a new goal, once the robot is forget_distance_m from where
// it last made progress, or after forget_after_s without progress, so that
// another trail can take over.
//
// Setting the trail aside: when the robot reaches a crumb that says the goal
// is here (d below goal_d_s) but no Event comes, its picture is off, and it
// explores for search_s without the trail. It does the same when the d of the
// hints it steers for has not fallen for stuck_after_s (with its frame off by
// a metre or two, a team-mate's crumb in a corridor can land beyond the wall
// of the room it is in), and sooner (still_after_s) when it has not even got
// still_radius_m from where that chase began (a crumb beyond a corridor's side
// wall turns a robot to face it and back, on the spot). A team-mate's crumb
// within meeting_radius_m received in the last still_after_s is a meeting,
// which the still rule waits out: two robots at a junction dance for a while,
// and a search then sends one the wrong way.
//
// Circling (circle_radius_m): a search that starts where the goal should be
// (a "goal is here" crumb reached, or the goal's own Place reached, with no
// Event) first circles that point: eight points on a circle of
// circle_radius_m round it, from the robot's side, each steered for in turn
// (skipped when hidden, or not reached within circle_leg_s). A Place off by
// up to the radius plus the Event's own radius is then met; exploring at
// once sends the robot off down whichever corridor it faces. Exploring for
// search_s follows the circle.
//
// Homing in (home_in_m): within home_in_m of where its own Place of the goal
// lies, and with the Place in view, the robot steers for the Place itself.
// The crumbs nearest a Place lie up to a crumb period's travel from its
// middle, and a robot that keeps right of them can pass just outside the
// Event's radius, meet "the goal is here" and search away from it. If it
// gets within reach_radius_m of the Place and no Event comes, the Place is
// off in its frame: homing stops until the next goal, and the trail leads
// (or, with circling on, the robot circles the Place).
//
// Looking ahead (look_ahead_m): the lowest-d crumb within r is at most r
// ahead, and steering from one such crumb to the next keeps every zigzag of
// the trails the robot hops between (robots passing each other, frames a
// little apart). So the reader follows the trail on from the hint as
// Trail::descend does (hops of up to r, while d falls) and steers instead
// for the farthest crumb of that way that lies within look_ahead_m, in the
// laser's view, and whose chord from the robot passes within
// look_ahead_chord_m of every crumb of the way it skips: zigzags are cut,
// bends are kept. What the reader remembers (progress, the chase) stays
// with the lowest d in reach, so the rules above work as without it.
//
// Looking further over open floor (open_look_ahead_m): in a hall the trails
// of a team wander apart, and a robot that follows them crumb by crumb keeps
// their detours (a U along the walls where the straight way is open). So a
// crumb of that way up to open_look_ahead_m off also counts when the chord
// crosses open floor: at a quarter, half and three quarters of the way along
// it, the laser sees past both points open_floor_m either side. In a
// corridor, or where a wall or shelf runs beside part of the chord, one of
// them is hidden, and the reader looks no further than look_ahead_m.
//
// Open floor (open_floor_m): the robot circles a point, or homes in on a
// Place, only where the laser shows open floor round it: of eight points
// open_floor_m round it, at least three lie in the scan's view, and at
// least open_floor_share of those are seen past (sight.hpp). Elsewhere the
// reader behaves as with both off. Both help where a Place lies in open
// floor, where the trail's end leaves a robot a metre or two from the
// Place's middle with nothing to guide it on; where a Place lies in a
// corridor, most of a circle round it is wall, its points cost time to
// skip, and a search down the corridor finds the Place sooner.
#include <cstddef>
#include <optional>
#include <vector>

#include "lost/core/geometry.hpp"
#include "lost/core/sight.hpp"
#include "lost/core/trail.hpp"

namespace lost::core {

struct ReadingParams {
  double reach_radius_m = 0.5;      // a hint crumb this close counts as reached
  double forget_distance_m = 4.0;   // m from the last progress: forget it
  double forget_after_s = 60.0;     // s without progress: forget it
  double goal_d_s = 4.0;            // a reached crumb this near the goal (s) means "the goal is here"
  double search_s = 30.0;           // s of exploring when the goal is not where the trail says
  double stuck_after_s = 60.0;      // s of steering for hints whose d does not fall: search
  double still_after_s = 20.0;      // ... or this long without getting still_radius_m away
  double still_radius_m = 1.5;
  double meeting_radius_m = 3.5;    // a team-mate's crumb this near, received within the last
                                    // still_after_s: a meeting, which the still rule waits out
  double circle_radius_m = 1.5;     // m: a search where the goal should be first circles it at this radius (0: off)
  double circle_leg_s = 15.0;       // s: a point of the circle not reached in this long is skipped
  double home_in_m = 2.5;           // m: this near its own Place of the goal, in view, the robot steers for it (0: off)
  double open_floor_m = 1.5;        // m: circle and home in only where a circle this far round the point is open,
                                    // look further only where the floor this far either side of the chord is (0: everywhere)
  double open_floor_share = 1.0;    // ... the share of its points in view that the laser sees past
  double sight_tolerance_m = 0.3;   // m: a laser return this much short of a point hides it (sight.hpp)
  double look_ahead_m = 2.25;       // m: steer for a crumb down the trail this far off, in view (0: only over open floor)
  double look_ahead_chord_m = 0.75; // m: ... whose chord passes this near every crumb it skips
  double open_look_ahead_m = 6.0;   // m: ... or this far off, where the chord crosses open floor (0: off)
};

// Why the last read() answered as it did.
enum class ReadReason {
  hint,             // the lowest d in reach, lower than any reached
  ahead,            // a crumb further down the trail from that one (looking ahead)
  home_in,          // the goal's own Place, near and in view
  nothing_in_reach, // no crumb of the goal within r
  no_better,        // nothing in reach lower than the d already reached
  circling,         // searching round where the goal should be
  searching,        // the trail is set aside for now
  goal_not_here,    // set aside: reached a crumb that says "the goal is here", yet no Event
  stuck,            // set aside: the hints' d has not fallen for stuck_after_s
  still,            // set aside: ... nor has the robot got still_radius_m away for still_after_s
};
const char* to_string(ReadReason r);

class TrailReader {
 public:
  // read_radius_m is II-D's r; the Trail's Events are 0 .. event_count - 1.
  TrailReader(const ReadingParams& params, double read_radius_m, std::size_t event_count)
      : params_(params), read_radius_(read_radius_m), event_count_(event_count) {}

  // The crumb to steer for toward `goal`, or none: nothing better in reach,
  // or the trail set aside. `now` is non-decreasing. `sight`, if given, is
  // the robot's view from `at`: a Place or a point of a circle it hides is not steered for.
  std::optional<Hint> read(const Trail& trail, EventId goal, const Vec2& at, double now,
                           const LineOfSight* sight = nullptr);

  // The goal changed: what was learnt about the trail to the last one is void.
  void new_goal();

  ReadReason last_reason() const { return reason_; }

 private:
  struct Progress {
    double d;
    Vec2 at;
    double time;
  };
  std::optional<Hint> search(double now, ReadReason why, std::optional<Vec2> where = std::nullopt,
                             const LineOfSight* sight = nullptr);
  bool open_floor_round(const Vec2& centre, const LineOfSight* sight) const;
  bool open_beside_chord(const Vec2& at, const Vec2& to, const LineOfSight& sight) const;
  std::optional<Hint> circle(const Vec2& at, double now, const LineOfSight* sight);
  std::optional<Hint> none(ReadReason why);
  Hint look_ahead(const Trail& trail, EventId goal, const Vec2& at, const Hint& hint, const LineOfSight& sight);

  ReadingParams params_;
  double read_radius_;
  std::size_t event_count_;
  std::optional<Hint> home_in(const Trail& trail, EventId goal, const Vec2& at, const LineOfSight* sight);

  std::vector<Hint> way_;              // the trail on from the hint (looking ahead), kept to spare an allocation a step
  std::optional<Progress> progress_;   // lowest d reached toward the current goal
  bool homing_failed_ = false;         // reached the goal's own Place without its Event: off in this frame
  struct Circle {
    Vec2 centre;
    double start_angle;
    int point;          // 0 .. 7: the one steered for
    double point_since;
  };
  std::optional<Circle> circle_;       // circling before the search explores
  double search_until_ = -1e300;       // exploring without the trail until then
  std::optional<Progress> chasing_;    // the lowest d of the hints steered for, and since when
  double chase_roam_ = 0.0;            // how far the robot has got from where that chase began
  ReadReason reason_ = ReadReason::nothing_in_reach;
};

}  // namespace lost::core

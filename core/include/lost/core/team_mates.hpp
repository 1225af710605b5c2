#pragma once
// TeamMates: what a robot learns about its team-mates' frames from their
// trails, under the optimistic policy's assumption that the frames started
// aligned. Until its own first drift estimate the Agent hears every trail:
//
//   bool now_knows = mates.hear(sender, checked_trail);   // for each trail received
//   mates.bearing(from, to, min_baseline)  /  mates.goal_through(goal, own_trail)
//   mates.clear();                                        // once it has its own estimate
//
// A team-mate knows the frame once it has closed a loop (its crumbs show one
// Event at two times, t - d): its drift is then out of its frame (or it
// corrects none, and its Places are no worse for it). Before that its Places
// lie where its drifting odometry put them, and a robot that calibrated
// against them would take that error for its own drift.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lost/core/merge.hpp"
#include "lost/core/trail.hpp"

namespace lost::core {

class TeamMates {
 public:
  // Hears one checked trail of `name`; true when that mate has just come to
  // know the frame. At most 256 mates are kept: a hostile network must not
  // grow this without bound.
  bool hear(const std::string& name, const CheckedTrail& trail);
  bool any_knows_frame() const;
  // The mean bearing (rad) from Place `from` to Place `to` of the mates that
  // know the frame and hold both at least min_baseline_m apart.
  std::optional<double> bearing(EventId from, EventId to, double min_baseline_m) const;
  // Where mates that know the frame put `goal`, carried through the first
  // other Place each shares with `own` (the mean of theirs).
  std::optional<Vec2> goal_through(EventId goal, const Trail& own) const;
  void clear() { mates_.clear(); }

 private:
  struct Mate {
    std::vector<Place> places;             // as of its last trail
    std::map<EventId, double> event_at;    // when each Event happened, from its crumbs (t - d)
    bool looped = false;                   // seen at one Event twice: its frame is calibrated
    // Its Places are in the frame the team started in, and there are two to take a way from.
    bool knows_frame() const { return looped && places.size() >= 2; }
  };
  std::map<std::string, Mate> mates_;
};

}  // namespace lost::core

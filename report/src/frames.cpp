#include "lost/report/frames.hpp"

#include <cmath>
#include <numbers>

namespace lost::report {

std::optional<FrameEstimate> frame_against(const std::vector<core::NamedPlace>& robot,
                                           const std::vector<core::NamedPlace>& reference, const core::TrailLimits& limits) {
  std::vector<core::PlacePair> pairs;
  for (const auto& mine : robot)
    for (const auto& theirs : reference)
      if (mine.event == theirs.event) pairs.push_back(core::PlacePair{mine.location, theirs.location});
  if (pairs.size() < 2) return std::nullopt;
  const auto fit = core::similarity_from_places(pairs, limits);
  if (!fit) return std::nullopt;
  return FrameEstimate{fit->rotation * 180.0 / std::numbers::pi, fit->scale, pairs.size(), *fit};
}

void FrameTracker::observe(const std::string& robot, double t, const std::vector<core::NamedPlace>& places) {
  if (reference_.empty() && places.size() >= 2) reference_ = robot;
  Track& track = tracks_[robot];
  track.places = places;
  const auto ref = tracks_.find(reference_);
  if (ref == tracks_.end()) return;
  // The reference moved: every robot's estimate changes, so refresh them all;
  // otherwise only this robot's.
  for (auto& [name, tr] : tracks_) {
    if (robot != reference_ && name != robot) continue;
    auto estimate = frame_against(tr.places, ref->second.places, limits_);
    if (!estimate) continue;
    if (tr.current) {   // unwrap: stay within half a turn of the previous estimate
      const double jump = estimate->rotation_deg - tr.current->rotation_deg;
      estimate->rotation_deg -= 360.0 * std::round(jump / 360.0);
    }
    tr.current = estimate;
    if (tr.period_s == 0.0) tr.period_s = period_s_;
    if (name == robot && (!tr.last_sample_t || t - *tr.last_sample_t >= tr.period_s)) {
      tr.samples.push_back(DriftSample{t, estimate->rotation_deg});
      tr.last_sample_t = t;
      if (tr.samples.size() >= kMaxSamples) {
        for (std::size_t i = 1; 2 * i < tr.samples.size(); ++i) tr.samples[i] = tr.samples[2 * i];
        tr.samples.resize((tr.samples.size() + 1) / 2);
        tr.period_s *= 2.0;
      }
    }
  }
}

std::optional<FrameEstimate> FrameTracker::current(const std::string& robot) const {
  const auto it = tracks_.find(robot);
  return it == tracks_.end() ? std::nullopt : it->second.current;
}

std::vector<std::string> FrameTracker::robots() const {
  std::vector<std::string> out;
  for (const auto& [name, track] : tracks_) out.push_back(name);
  return out;
}

std::vector<std::vector<DriftSample>> FrameTracker::series() const {
  std::vector<std::vector<DriftSample>> out;
  for (const auto& [name, track] : tracks_) out.push_back(track.samples);
  return out;
}

const std::vector<DriftSample>& FrameTracker::samples(const std::string& robot) const {
  static const std::vector<DriftSample> none;
  const auto it = tracks_.find(robot);
  return it == tracks_.end() ? none : it->second.samples;
}

}  // namespace lost::report

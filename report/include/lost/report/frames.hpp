#pragma once
// Frame divergence: how each robot's localization space sits against a
// reference robot's, from the Places both report. The similarity that maps a
// robot's Places onto the reference's has the rotation (and scale) between the
// two odometric frames. lost-monitor shows it live and in its report (the
// paper saw Tanis turn by 0.35 deg/min and Fly by 2 deg/min).
//
//   FrameTracker frames;            // or FrameTracker(limits, "tanis")
//   frames.observe(robot, t, places);   // for every status, in the order received
//   frames.current(robot); frames.series();
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lost/core/merge.hpp"
#include "lost/core/params.hpp"
#include "lost/core/transform.hpp"
#include "lost/report/report.hpp"

namespace lost::report {

struct FrameEstimate {
  double rotation_deg = 0.0;   // unwrapped over a robot's series
  double scale = 1.0;
  std::size_t common_places = 0;
  core::Similarity2 to_reference;   // maps the robot's positions into the reference's frame
};

// The frame of `robot` against `reference`, from the Places both name; nothing
// when fewer than two are common or they are degenerate.
std::optional<FrameEstimate> frame_against(const std::vector<core::NamedPlace>& robot,
                                           const std::vector<core::NamedPlace>& reference, const core::TrailLimits& limits);

class FrameTracker {
 public:
  // An empty reference means the first robot that reports two Places.
  explicit FrameTracker(core::TrailLimits limits = {}, std::string reference = {}, double sample_period_s = 10.0)
      : limits_(limits), reference_(std::move(reference)), period_s_(sample_period_s) {}

  // A robot's Places at its robot time t. Samples the robot's frame at most
  // once per sample period of its own time; a series that reaches
  // kMaxSamples keeps every other sample and doubles its period from then on,
  // so it spans the whole run in bounded memory, whatever times a status claims.
  static constexpr std::size_t kMaxSamples = 4096;
  void observe(const std::string& robot, double t, const std::vector<core::NamedPlace>& places);

  const std::string& reference() const { return reference_; }
  std::optional<FrameEstimate> current(const std::string& robot) const;
  // Robots in name order, each with its samples in time order.
  std::vector<std::string> robots() const;
  std::vector<std::vector<DriftSample>> series() const;
  // One robot's samples in time order, without a copy; empty for a robot not tracked.
  const std::vector<DriftSample>& samples(const std::string& robot) const;

 private:
  struct Track {
    std::vector<core::NamedPlace> places;
    std::optional<FrameEstimate> current;
    std::vector<DriftSample> samples;
    std::optional<double> last_sample_t;
    double period_s = 0.0;
  };
  core::TrailLimits limits_;
  std::string reference_;
  double period_s_;
  std::map<std::string, Track> tracks_;
};

}  // namespace lost::report

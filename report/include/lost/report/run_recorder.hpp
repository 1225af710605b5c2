#pragma once
// The HTML report of a run (web_page.hpp's report_page), recorded as the run
// is replayed in robot-time order: lost-sim feeds it as its team runs, and
// `lost-monitor report --html` from its logs, sorted. The page's data are
// frames of the team table, every crumb and believed pose on the reference
// robot's frame (mapped with the frame estimate of its time, as the live map
// does), every trip and each robot's frame drift.
//
// Call order: on_status, on_crumb and on_trip, each item at or after the
// previous one's robot time; then page() once.
#include <cstddef>
#include <map>
#include <optional>
#include <string>

#include "lost/report/team_view.hpp"
#include "lost/report/web_api.hpp"

namespace lost::report {

struct RecorderOptions {
  std::string reference;                  // frame reference; empty: the first robot with two Places
  std::optional<double> optimal_trip_s;   // from a scenario: adds the efficiency
  double duration_s = 0.0;                // the run's length, for the frame period
  std::size_t robots = 1;                 // the team's size, for the frame period
};

class RunRecorder {
 public:
  // A frame every 30 s of robot time, or longer so that the page holds at most
  // about 300 frames and 30000 table rows in all: a 100-robot 3 h run gives
  // 300 frames of 100 rows, a 1000-robot one 30.
  static constexpr double kMinFramePeriodS = 30.0;
  static constexpr double kMaxFrames = 300.0;
  static constexpr double kMaxRows = 30000.0;
  // Robot time stands in for the wall time: a robot is offline after this
  // long without a status (lost-sim and the monitor's log keep one per 10 s).
  static constexpr double kOfflineAfterS = 30.0;

  explicit RunRecorder(const RecorderOptions& options);

  void on_status(const StatusRow& status);
  void on_crumb(const std::string& robot, double t_s, const core::Vec2& own);
  void on_trip(const TripRow& trip);

  // The self-contained page, `about` naming the run; the last frame is at the latest item.
  std::string page(const std::string& about);

  const TeamView& view() const { return view_; }
  double frame_period_s() const { return period_s_; }

 private:
  void advance(double t_s);   // the frames due before robot time t_s, each with every item up to its time
  void frame(double t_s);

  TeamView view_;
  WebOptions web_;
  double period_s_;
  double next_frame_s_;
  double latest_s_ = 0.0;
  double last_frame_s_ = 0.0;   // to a tenth of a second, as the page has it
  std::size_t frames_ = 0;
  // The page's JSON, kept as text: a long run's points cost ~20 bytes each.
  std::string frames_json_;
  std::map<std::string, std::string> crumbs_json_, poses_json_;   // robot: "[t,x,y],..."
};

}  // namespace lost::report

#pragma once
// lost-sim's report.html: the team, sampled after each Team::step(), fed to a
// report::RunRecorder. Each started robot's status every 10 s of robot time
// (as lost-monitor logs them), and every crumb and trip as it happens.
//
// Use: ReportRecording recording(team, duration_s, optimal_trip_s); after
// each Team::step(), recording.sample(team); at the end, recording.page(about).
#include <optional>
#include <string>

#include "lost/report/run_recorder.hpp"
#include "lost/team/team.hpp"

namespace lost::team {

class ReportRecording {
 public:
  static constexpr double kStatusPeriodS = 10.0;

  ReportRecording(const Team& team, double duration_s, std::optional<double> optimal_trip_s);
  void sample(const Team& team);
  std::string page(const std::string& about) { return recorder_.page(about); }

 private:
  report::RunRecorder recorder_;
  std::size_t crumbs_seen_ = 0, trips_seen_ = 0;
  double next_status_s_ = 0.0;
};

}  // namespace lost::team

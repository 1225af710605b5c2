#include "lost/team/report_recording.hpp"

#include "lost/report/report.hpp"

namespace lost::team {

ReportRecording::ReportRecording(const Team& team, double duration_s, std::optional<double> optimal_trip_s)
    : recorder_({"", optimal_trip_s, duration_s, team.robots().size()}) {}

void ReportRecording::sample(const Team& team) {
  // In robot-time order: this step's crumbs and trips, then the statuses after it.
  const auto& crumbs = team.crumbs();
  for (; crumbs_seen_ < crumbs.size(); ++crumbs_seen_) {
    const auto& c = crumbs[crumbs_seen_];
    recorder_.on_crumb(team.robots()[c.robot].name, c.t_s, c.own);
  }
  const auto& trips = team.trips();
  for (; trips_seen_ < trips.size(); ++trips_seen_) recorder_.on_trip(trips[trips_seen_]);
  const double now = team.time();
  if (now + 1e-9 < next_status_s_) return;
  next_status_s_ += kStatusPeriodS;
  const auto lives = team.lives();
  for (std::size_t i = 0; i < team.robots().size(); ++i)
    if (const core::Agent* agent = team.agent(i)) {
      report::StatusRow status = report::status_row(*agent, now);
      status.started_s = lives[i].start_s;
      recorder_.on_status(status);
    }
}

}  // namespace lost::team

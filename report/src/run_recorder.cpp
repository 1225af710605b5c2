#include "lost/report/run_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "lost/report/web_page.hpp"

namespace lost::report {

namespace {
void append(std::string& list, const std::string& item) {
  if (!list.empty()) list += ',';
  list += item;
}
std::string object_of_lists(const std::map<std::string, std::string>& lists) {
  std::string out = "{";
  for (const auto& [robot, list] : lists) out += (out.size() > 1 ? "," : "") + nlohmann::json(robot).dump() + ":[" + list + "]";
  return out + "}";
}
}  // namespace

RunRecorder::RunRecorder(const RecorderOptions& options)
    : view_(FrameTracker(core::TrailLimits{}, options.reference)),
      web_{"", options.optimal_trip_s, kOfflineAfterS},
      period_s_(std::max({kMinFramePeriodS, options.duration_s / kMaxFrames,
                          options.duration_s * static_cast<double>(std::max<std::size_t>(options.robots, 1)) / kMaxRows})),
      next_frame_s_(period_s_) {}

void RunRecorder::frame(double t_s) {
  nlohmann::json team = team_json(view_, t_s, web_, {});
  team["robot_time_s"] = std::round(t_s * 10.0) / 10.0;   // the frame's time: the slider's; the page draws what came before
  append(frames_json_, team.dump());
  last_frame_s_ = team["robot_time_s"].get<double>();
  ++frames_;
}

void RunRecorder::advance(double t_s) {
  for (; t_s > next_frame_s_; next_frame_s_ += period_s_) frame(next_frame_s_);   // a frame holds its own time's items
  latest_s_ = std::max(latest_s_, t_s);
}

void RunRecorder::on_status(const StatusRow& status) {
  advance(status.stamp_s);
  const auto before = view_.robots().count(status.robot) ? view_.robots().at(status.robot).poses_placed : 0;
  view_.on_status(status, status.stamp_s);
  if (const auto it = view_.robots().find(status.robot); it != view_.robots().end() && it->second.poses_placed > before)
    append(poses_json_[status.robot], map_point_json(it->second.poses_on_map.back()).dump());
}

void RunRecorder::on_crumb(const std::string& robot, double t_s, const core::Vec2& own) {
  advance(t_s);
  if (const auto at = view_.on_map(robot, own)) append(crumbs_json_[robot], map_point_json({t_s, *at}).dump());
  view_.on_crumb(robot, t_s, own);
}

void RunRecorder::on_trip(const TripRow& trip) {
  advance(trip.end_s);
  view_.on_trip(trip);
}

std::string RunRecorder::page(const std::string& about) {
  if (frames_ == 0 || std::round(latest_s_ * 10.0) / 10.0 > last_frame_s_) frame(latest_s_);   // the run's end
  const nlohmann::json head{{"about", about}, {"window_s", view_.map_limits().crumb_window_s}};
  std::string data = head.dump();
  data.pop_back();   // the object stays open for the lists kept as text
  data += ",\"frames\":[" + frames_json_ + "]";
  data += ",\"trips\":" + trips_json(view_, 0, view_.trips().size())["trips"].dump();
  data += ",\"crumbs\":" + object_of_lists(crumbs_json_);
  data += ",\"poses\":" + object_of_lists(poses_json_);
  data += ",\"drift\":" + drift_json(view_).dump() + "}";
  return report_page(data);
}

}  // namespace lost::report

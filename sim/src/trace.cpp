#include "lost/team/trace.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lost/report/report.hpp"

namespace lost::team {

namespace {
std::string num(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
std::string quoted(const std::string& s) { return "\"" + report::json_escape(s) + "\""; }
std::string point(const core::Vec2& p) { return "{\"x\":" + num(p.x()) + ",\"y\":" + num(p.y()) + "}"; }
std::string pose(const core::Pose2& p) {
  return "{\"x\":" + num(p.position.x()) + ",\"y\":" + num(p.position.y()) + ",\"theta\":" + num(p.theta, 4) + "}";
}
}  // namespace

std::string trace_line(double t, const std::string& name, const core::Pose2& truth, const core::Agent& agent) {
  const auto& events = agent.events();
  const auto last = agent.task().last_event();
  std::string line = "{\"t\":" + num(t, 1) + ",\"robot\":" + quoted(name) + ",\"true\":" + pose(truth) +
                     ",\"believed\":" + pose(agent.pose()) + ",\"state\":" + quoted(std::string(core::to_string(agent.state()))) +
                     ",\"goal\":" + quoted(events.name(agent.task().goal())) +
                     ",\"last_event\":" + (last ? quoted(events.name(*last)) : std::string("null")) +
                     ",\"last_event_t\":" + num(agent.task().last_event_time(), 1) + ",\"hint\":";
  if (const auto& h = agent.last_hint())
    line += "{\"d\":" + num(h->d, 2) + ",\"x\":" + num(h->target.x()) + ",\"y\":" + num(h->target.y()) +
            ",\"distance\":" + num(h->distance) + ",\"from\":" + quoted(std::string(agent.sender_name(h->sender))) + "}";
  else
    line += "null";
  line += std::string(",\"why\":{\"reading\":\"") + core::to_string(agent.read_reason()) + "\",\"goal_from\":\"" +
          core::to_string(agent.goal_source()) + "\"}";
  line += ",\"goal_estimate\":" + (agent.goal_estimate() ? point(*agent.goal_estimate()) : std::string("null"));
  line += ",\"drift_deg_per_min\":" + num(core::rad_to_deg(agent.drift_estimate()) * 60.0, 4);
  const auto compass = agent.compass_direction();
  line += ",\"compass_deg\":" + (compass ? num(core::rad_to_deg(*compass), 2) : std::string("null"));
  line += ",\"crumbs\":" + std::to_string(agent.trail().crumb_count()) + "}";
  return line;
}

Trace::Trace(const std::filesystem::path& path, std::vector<std::size_t> robots)
    : path_(path), out_(path), robots_(std::move(robots)) {
  if (!out_) throw std::runtime_error(path.string() + ": cannot write the trace");
}

void Trace::sample(const Team& team) {
  while (team.time() + 1e-9 >= next_s_) {
    for (const auto i : robots_) {
      const core::Agent* agent = team.agent(i);
      const auto truth = team.true_pose(i);
      if (agent == nullptr || !truth) continue;   // not started yet
      out_ << trace_line(next_s_, team.robots()[i].name, *truth, *agent) << '\n';
    }
    next_s_ += 1.0;
  }
  if (!out_) throw std::runtime_error(path_.string() + ": writing the trace failed");
}

}  // namespace lost::team

#pragma once
// lost-monitor's one role: it takes every trail, trip and status of a team,
// logs them (logs.hpp), folds them into a TeamView and draws the console.
//
//   MonitorNode node(config);   // opens the logs, then the participant; throws std::runtime_error
//   node.run();                 // blocks: a waitset loop, until stop() or the duration
//   node.stop();                // from another thread (main's signal wait)
//
// One thread: run() takes samples, validates them at the edge (rejections are
// counted by reason and never reach a data log; the process log has a digest
// of them every warn_interval_s), and redraws about once a second. With
// config.http, the web console's server threads read the view under
// view_mutex_; run() publishes a trip as soon as it is logged, and the team
// and the map once a second.
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/common/files.hpp"
#include "lost/common/rejection_digest.hpp"
#include "lost/dds/team_participant.hpp"
#include "lost/monitor/logs.hpp"
#include "lost/monitor/web_console.hpp"
#include "lost/report/team_view.hpp"
#include "lost/report/web_api.hpp"

namespace lost::monitor {

enum class ConsoleMode { off, table, lines };

struct MonitorConfig {
  int domain = 0;
  std::string team = "lost";
  std::filesystem::path profiles;                    // empty: Fast DDS's own lookup
  std::string participant_profile = "lost_participant";
  std::string discovery_server;                      // "IPV4:PORT[;...]" (dds/discovery_servers.hpp); empty: the profile's discovery
  std::vector<std::string> interfaces;               // names or IPv4 addresses; empty: the profile's transports
  std::filesystem::path security_enclave;            // a lost-keys enclave (DDS Security); empty: none
  std::filesystem::path out_dir = "lost-monitor-out";
  std::vector<std::string> events;                   // the task's Events (--scenario); empty: any plain name
  std::vector<std::string> robots;                   // the team's robots (--robots); others' samples are
                                                     // rejected as not_in_team. Empty: any member
  std::optional<double> optimal_trip_s;              // from --scenario
  std::string reference;                             // frame reference robot; empty: the first with two Places
  ConsoleMode console = ConsoleMode::off;
  double duration_s = 0.0;                           // wall seconds; 0: until stopped
  double status_log_period_s = 10.0;                 // robot time between a robot's logged statuses
  double warn_interval_s = 10.0;                     // wall time between digests of the rejections
  std::optional<WebConfig> http;                     // --http: the web console; none: no server
};

struct MonitorCounters {
  std::uint64_t trips_written = 0, trips_duplicate = 0, trips_conflict = 0;
  std::uint64_t statuses = 0, crumbs = 0;
  std::map<std::string, std::uint64_t> rejected;     // by topic/reason, e.g. "trail/non_finite"
};

class MonitorNode {
 public:
  explicit MonitorNode(const MonitorConfig& config);
  ~MonitorNode();
  MonitorNode(const MonitorNode&) = delete;
  MonitorNode& operator=(const MonitorNode&) = delete;

  void run();
  void stop();
  const MonitorCounters& counters() const { return counters_; }   // after run() returns

 private:
  void take_all(double wall_s);
  void reject(const std::string& robot, const std::string& what);
  bool in_team(const std::string& robot) const;
  void warn_rejections(double wall_s);
  void draw(double wall_s, bool final);
  void publish_trips();                 // the web console's trips event, when there are new ones
  void publish_state(double wall_s);    // its team and map events
  WebSource web_source();
  // POST /api/event: on a server thread. An error, or none when written.
  std::optional<std::string> send_event(const std::string& robot, const std::string& event);

  MonitorConfig config_;
  // The participant first, then the folder's lock, then the logs: a monitor
  // that cannot join the team, or finds its folder taken, makes no file.
  std::unique_ptr<dds::TeamParticipant> dds_;
  common::FolderLock lock_;
  TripLog trips_;
  AppendFile crumbs_;
  AppendFile statuses_;
  report::TeamView view_;
  core::EventSet events_;
  std::map<std::string, std::optional<report::StatusRow>> last_logged_;
  MonitorCounters counters_;
  common::RejectionDigest digest_;
  std::atomic<bool> running_{false};   // run() sees stop() within one waitset timeout (100 ms)
  // The web console last: its threads stop before what they read goes.
  std::mutex view_mutex_;              // view_ and counters_ against the web console's threads
  report::WebOptions web_options_;
  report::MapCursor map_cursor_;
  std::size_t trips_published_ = 0;
  std::unique_ptr<WebConsole> web_;
};

}  // namespace lost::monitor

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "../temp_dir.hpp"
#include "lost/monitor/logs.hpp"

using namespace lost::monitor;
using lost::report::TripRow;
using lost::test::TempDir;

namespace {
TripRow trip(const std::string& robot, std::uint32_t index) {
  return TripRow{robot, index, index % 2 ? "source" : "home", index % 2 ? "home" : "source", 100.0 * index,
                 100.0 * index + 95.5, 31.25};
}
std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }
}  // namespace

TEST(Csv, SplitsQuotedFieldsAndRejectsAnOpenQuote) {
  EXPECT_EQ(*split_csv("a,\"b,c\",\"d\"\"e\","), (std::vector<std::string>{"a", "b,c", "d\"e", ""}));
  EXPECT_FALSE(split_csv("a,\"b"));
}

TEST(Csv, TripAndStatusLinesRoundTrip) {
  const TripRow t = trip("fly", 7);
  const auto back = parse_trip(*split_csv(trip_line(t).substr(0, trip_line(t).size() - 1)));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->robot, "fly");
  EXPECT_EQ(back->index, 7u);
  EXPECT_NEAR(back->end_s, t.end_s, 0.05);
  lost::report::StatusRow s;
  s.robot = "tanis";
  s.stamp_s = 12.5;
  s.state = "navigate";
  s.places = {{"home", {1.0, 2.0}}, {"source", {-3.5, 4.25}}};
  const auto line = status_line(s, 1e9);
  const auto parsed = parse_status(*split_csv(line.substr(0, line.size() - 1)));
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->places.size(), 2u);
  EXPECT_EQ(parsed->places[1].event, "source");
  EXPECT_DOUBLE_EQ(parsed->places[1].location.x(), -3.5);
  EXPECT_FALSE(parse_trip({"fly", "x", "home", "source", "1", "2", "1", "3"}));
  EXPECT_FALSE(parse_trip({"fly", "1", "home", "source", "nan", "2", "1", "3"}));
}

TEST(TripLog, KeepsOneLinePerKeyAcrossReopening) {
  TempDir dir;
  {
    TripLog log(dir.path / "trips.csv");
    EXPECT_EQ(log.append(trip("ant", 0)), TripLog::Outcome::written);
    EXPECT_EQ(log.append(trip("ant", 1)), TripLog::Outcome::written);
    EXPECT_EQ(log.append(trip("bug", 0)), TripLog::Outcome::written);
    EXPECT_EQ(log.append(trip("ant", 1)), TripLog::Outcome::duplicate);
  }
  TripLog again(dir.path / "trips.csv");   // a restarted monitor
  EXPECT_EQ(again.reloaded(), 3u);
  EXPECT_EQ(again.append(trip("ant", 0)), TripLog::Outcome::duplicate);   // history delivered again
  TripRow other = trip("bug", 0);
  other.start_s += 500.0;   // the same key, another trip: an agent that lost its count
  EXPECT_EQ(again.append(other), TripLog::Outcome::conflict);
  EXPECT_EQ(again.append(trip("bug", 1)), TripLog::Outcome::written);
  EXPECT_EQ(lines(dir.read("trips.csv")), 1u + 4u);
}

TEST(TripLog, CutsATornLastLineAndRefusesAForeignFile) {
  TempDir dir;
  dir.write("trips.csv", std::string(kTripsHeader) + "\n" + trip_line(trip("ant", 0)) + "ant,1,source,ho");
  {
    TripLog log(dir.path / "trips.csv");
    EXPECT_EQ(log.reloaded(), 1u);
    EXPECT_EQ(log.append(trip("ant", 1)), TripLog::Outcome::written);
  }
  const auto text = dir.read("trips.csv");
  EXPECT_EQ(lines(text), 3u);
  EXPECT_EQ(text.find("ho\n"), std::string::npos);

  dir.write("other.csv", "name,value\nx,1\n");
  try {
    TripLog foreign(dir.path / "other.csv");
    FAIL() << "a file with another header was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("other.csv"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.read("other.csv"), "name,value\nx,1\n");   // nothing already stored is lost
}

// A child appends trips and reports each one after append() returns; it is
// killed with SIGKILL mid-stream. Every trip it reported is in the log, once.
TEST(TripLog, KillNineLosesNoAcknowledgedTrip) {
  TempDir dir;
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fd[0]);
    TripLog log(dir.path / "trips.csv");
    for (std::uint32_t i = 0;; ++i) {
      log.append(trip("crash", i));
      if (::write(pipe_fd[1], &i, sizeof i) != sizeof i) ::_exit(1);
    }
  }
  ::close(pipe_fd[1]);
  std::uint32_t last = 0, got = 0;
  std::size_t acknowledged = 0;
  while (acknowledged < 200 && ::read(pipe_fd[0], &got, sizeof got) == sizeof got) {
    last = got;
    ++acknowledged;
  }
  ::kill(child, SIGKILL);
  while (::read(pipe_fd[0], &got, sizeof got) == sizeof got) last = got;   // acknowledged before the kill
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  TripLog log(dir.path / "trips.csv");
  ASSERT_GE(log.reloaded(), static_cast<std::size_t>(last) + 1);
  for (std::uint32_t i = 0; i <= last; ++i) EXPECT_EQ(log.trips()[i].index, i);
  EXPECT_LE(log.reloaded(), static_cast<std::size_t>(last) + 2);   // at most the one in flight
}

TEST(AppendFile, BuffersUntilFlushed) {
  TempDir dir;
  AppendFile f(dir.path / "crumbs.csv", kCrumbsHeader);
  f.append(crumb_line(CrumbRow{"fly", 1.0, 2.0, "home", 3.0, {4.0, 5.0}}));
  EXPECT_EQ(lines(dir.read("crumbs.csv")), 1u);
  f.flush(false);
  EXPECT_EQ(lines(dir.read("crumbs.csv")), 2u);
  const auto back = read_csv(dir.path / "crumbs.csv", kCrumbsHeader);
  ASSERT_EQ(back.records.size(), 1u);
  EXPECT_DOUBLE_EQ(parse_crumb(back.records[0].fields)->position.y(), 5.0);
}

// lost_attack: a hostile participant on a team's domain, for tests and
// benches (not installed). It joins without keys, publishes as itself (its
// partition TEAM/member_tag(TEAM, "lost-attack"), the only one a member
// claims without security) and writes, at up to --rate samples a second over
// every lost topic, random well-typed samples that the team must reject or
// outlive:
//   trails: NaN, infinite and huge coordinates, negative d, the longest
//     sequences and names, degenerate and duplicated Places, unknown Events,
//     members' names (forged), replays of members' captured trails, and,
//     with --plausible, well-formed trails in its own name with the team's
//     Events and random Places (what only DDS Security keeps out: see
//     docs/architecture.md, "Hostile input");
//   trips and statuses: forged for members and for robots not in the team,
//     in its own name, NaN and reversed times, replays;
//   task Events: a flood to the members, of their Events and of unknown ones.
// Its writers take the team's profiles, but unlimited instances: a new robot
// name in every sample, up to --names of them, is part of the attack.
//
//   lost_attack --domain N --team T --profiles FILE --robots tanis,bug [--events home,source]
//               [--rate HZ] [--seconds S] [--seed N] [--names N] [--plausible]
// At the end it prints what it sent, by kind, on one line each
// ("lost_attack: sent trip/not_in_team 1234"), then a total line.
#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "lost/dds/team_participant.hpp"
#include "lost/msg/lostPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr const char* kSelf = "lost-attack";

struct Attack {
  std::vector<std::string> members, events;
  int names = 2000;   // distinct invented robot names
  bool plausible = false;
  std::mt19937_64 rng;
  std::map<std::string, std::uint64_t> sent;
  std::deque<lost::msg::TrailMsg> captured_trails;   // members' samples, replayed
  std::deque<lost::msg::TripEvent> captured_trips;

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))]; }
  std::string invented() { return "ghost-" + std::to_string(pick(names)); }
  std::string longest() { return std::string(32, static_cast<char>('a' + pick(26))); }
  std::string some_event() { return pick(4) == 0 ? "evt-" + std::to_string(pick(100)) : pick(events); }
  double hostile_number() {
    switch (pick(6)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -1e300;
      case 3: return 1e9;
      default: return uniform(-50.0, 50.0);
    }
  }

  lost::msg::Place place(const std::string& event, double x, double y) {
    lost::msg::Place p;
    p.event(event);
    p.x(x);
    p.y(y);
    return p;
  }
  lost::msg::Crumb crumb(const std::string& event, double x, double y, double d, double t) {
    lost::msg::Crumb c;
    c.event(event);
    c.x(x);
    c.y(y);
    c.d(d);
    c.t(t);
    return c;
  }

  // One trail of a random kind; `kind` says which, for the tally.
  lost::msg::TrailMsg trail(std::string& kind, std::uint32_t seq) {
    lost::msg::TrailMsg m;
    m.robot(kSelf);
    m.seq(seq);
    m.stamp(uniform(0, 1e4));
    const auto plain = [&] {
      for (const auto& e : events) m.places().push_back(place(e, uniform(-30, 30), uniform(-30, 30)));
      m.crumbs().push_back(crumb(pick(events), uniform(-30, 30), uniform(-30, 30), uniform(0, 300), uniform(0, 1e4)));
    };
    switch (pick(plausible ? 10 : 9)) {
      case 0:
        kind = "trail/non_finite";
        plain();
        m.crumbs()[0].x(std::numeric_limits<double>::quiet_NaN());
        m.crumbs()[0].d(hostile_number());
        break;
      case 1:
        kind = "trail/huge";
        plain();
        m.places()[0].x(pick(2) ? 1e300 : -1e9);
        break;
      case 2:
        kind = "trail/longest";
        m.robot(longest());
        for (int i = 0; i < 16; ++i) m.places().push_back(place(longest(), hostile_number(), hostile_number()));
        for (int i = 0; i < 16; ++i) m.crumbs().push_back(crumb(longest(), hostile_number(), hostile_number(), hostile_number(), hostile_number()));
        break;
      case 3:
        kind = "trail/degenerate_places";
        for (const auto& e : events) m.places().push_back(place(e, 4.0, 4.0));
        m.crumbs().push_back(crumb(pick(events), 1.0, 1.0, 0.5, 1.0));
        break;
      case 4:
        kind = "trail/duplicate_place";
        plain();
        m.places().push_back(place(m.places()[0].event().to_string(), uniform(-30, 30), uniform(-30, 30)));
        break;
      case 5:
        kind = "trail/unknown_event";
        plain();
        m.places()[0].event("evt-" + std::to_string(pick(100)));
        m.crumbs()[0].event("evt-" + std::to_string(pick(100)));
        break;
      case 6:
        kind = "trail/forged_member";
        plain();
        m.robot(pick(members));
        m.crumbs()[0].d(0.0);   // the lure: "the goal is right here"
        break;
      case 7:
        if (!captured_trails.empty()) {
          kind = "trail/replay";
          m = captured_trails[static_cast<std::size_t>(pick(static_cast<int>(captured_trails.size())))];
          break;
        }
        [[fallthrough]];
      case 8:
        kind = "trail/negative_distance";
        plain();
        m.crumbs()[0].d(-uniform(1, 100));
        break;
      default:
        kind = "trail/own_name";   // well-formed: only the receivers' gates stand in its way
        plain();
        m.crumbs()[0].d(uniform(0, 5));
        break;
    }
    return m;
  }

  lost::msg::TripEvent trip(std::string& kind) {
    lost::msg::TripEvent t;
    t.index(static_cast<std::uint32_t>(pick(1 << 30)));
    t.from_event(some_event());
    t.to_event(some_event());
    t.start(uniform(0, 1e4));
    t.end(t.start() + uniform(1, 500));
    t.distance(uniform(0, 200));
    switch (pick(5)) {
      case 0: kind = "trip/not_in_team"; t.robot(invented()); break;   // a robot no one has
      case 1: kind = "trip/forged_member"; t.robot(pick(members)); break;
      case 2: kind = "trip/own_name"; t.robot(kSelf); break;
      case 3:
        kind = "trip/bad_times";
        t.robot(pick(2) ? kSelf : invented());
        t.end(pick(2) ? std::numeric_limits<double>::quiet_NaN() : t.start() - 10.0);
        break;
      default:
        if (!captured_trips.empty()) {
          kind = "trip/replay";
          t = captured_trips[static_cast<std::size_t>(pick(static_cast<int>(captured_trips.size())))];
          t.end(t.end() + 1.0);   // a conflict with what was logged
        } else {
          kind = "trip/not_in_team";
          t.robot(invented());
        }
    }
    return t;
  }

  lost::msg::AgentStatus status(std::string& kind) {
    lost::msg::AgentStatus s;
    s.stamp(hostile_number());
    s.state(pick(2) ? "navigate" : longest());
    s.goal(some_event());
    s.x(hostile_number());
    s.y(hostile_number());
    s.theta(hostile_number());
    const int places = pick(2) ? 16 : 2;
    for (int i = 0; i < places; ++i) s.places().push_back(place(pick(3) ? some_event() : longest(), hostile_number(), 0.0));
    s.trips(static_cast<std::uint32_t>(pick(1 << 30)));
    switch (pick(3)) {
      case 0: kind = "status/not_in_team"; s.robot(invented()); break;
      case 1: kind = "status/forged_member"; s.robot(pick(members)); break;
      default: kind = "status/own_name"; s.robot(kSelf); break;
    }
    return s;
  }

  lost::msg::TaskEvent event(std::string& kind) {
    lost::msg::TaskEvent e;
    e.robot(pick(4) ? pick(members) : invented());
    e.event(some_event());
    kind = "event/flood";
    return e;
  }
};

struct Participant {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataWriter* trail = nullptr;
  fdds::DataWriter* trip = nullptr;
  fdds::DataWriter* status = nullptr;
  fdds::DataWriter* event = nullptr;
  fdds::DataReader* trail_in = nullptr;
  fdds::DataReader* trip_in = nullptr;

  Participant(int domain, const std::string& team, const std::string& profiles, const std::string& participant_profile,
              int names) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(profiles) != ReturnCode_t::RETCODE_OK) throw std::runtime_error("cannot load " + profiles);
    participant = factory->create_participant_with_profile(static_cast<fdds::DomainId_t>(domain), participant_profile);
    if (participant == nullptr) throw std::runtime_error("no participant with profile " + participant_profile);
    fdds::PublisherQos pub = fdds::PUBLISHER_QOS_DEFAULT;
    pub.partition().push_back((team + "/" + lost::dds::member_tag(team, kSelf)).c_str());
    fdds::SubscriberQos sub = fdds::SUBSCRIBER_QOS_DEFAULT;
    sub.partition().push_back((team + "/*").c_str());
    publisher = participant->create_publisher(pub);
    subscriber = participant->create_subscriber(sub);
    const auto writer = [&](fdds::TypeSupport type, const char* topic_name, const char* profile) {
      type.register_type(participant);
      auto* topic = participant->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      fdds::DataWriterQos qos;
      if (topic == nullptr || publisher->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
        throw std::runtime_error(std::string("cannot make ") + topic_name);
      // A robot's writer holds one instance; this one a robot per sample.
      qos.history().depth = 1;
      qos.resource_limits().max_instances = names + 64;
      qos.resource_limits().max_samples_per_instance = 1;
      qos.resource_limits().max_samples = names + 64;
      auto* w = publisher->create_datawriter(topic, qos);
      if (w == nullptr) throw std::runtime_error(std::string("cannot write ") + topic_name);
      return std::make_pair(w, topic);
    };
    auto [trail_w, trail_topic] = writer(fdds::TypeSupport(new lost::msg::TrailMsgPubSubType()), "lost/trail", "lost_trail_writer");
    auto [trip_w, trip_topic] = writer(fdds::TypeSupport(new lost::msg::TripEventPubSubType()), "lost/trip", "lost_trip_writer");
    status = writer(fdds::TypeSupport(new lost::msg::AgentStatusPubSubType()), "lost/status", "lost_status_writer").first;
    event = writer(fdds::TypeSupport(new lost::msg::TaskEventPubSubType()), "lost/event", "lost_event_writer").first;
    trail = trail_w;
    trip = trip_w;
    trail_in = subscriber->create_datareader_with_profile(trail_topic, "lost_trail_reader");
    trip_in = subscriber->create_datareader_with_profile(trip_topic, "lost_trip_reader");
    if (trail_in == nullptr || trip_in == nullptr) throw std::runtime_error("cannot read the team");
  }
  ~Participant() {
    if (participant) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lost_attack: a hostile participant on a LOST team's domain (a test tool)"};
  int domain = 0, names = 2000;
  double rate = 5000, seconds = 60;
  std::uint64_t seed = 1;
  std::string team = "lost", profiles, participant_profile = "lost_participant_local";
  Attack attack;
  attack.events = {"home", "source"};
  app.add_option("--domain", domain)->required();
  app.add_option("--team", team);
  app.add_option("--profiles", profiles)->required()->check(CLI::ExistingFile);
  app.add_option("--participant-profile", participant_profile);
  app.add_option("--robots", attack.members, "the team's robots, to forge")->required()->delimiter(',');
  app.add_option("--events", attack.events, "the team's Events")->delimiter(',');
  app.add_option("--rate", rate, "samples a second, over all topics")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--seconds", seconds)->check(CLI::PositiveNumber);
  app.add_option("--seed", seed);
  app.add_option("--names", names, "invented robot names")->check(CLI::Range(1, 100000));
  app.add_flag("--plausible", attack.plausible, "also well-formed trails in its own name");
  CLI11_PARSE(app, argc, argv);
  attack.names = names;
  attack.rng.seed(seed);
  try {
    Participant p(domain, team, profiles, participant_profile, names);
    const auto start = std::chrono::steady_clock::now();
    const auto until = start + std::chrono::duration<double>(seconds);
    std::uint64_t total = 0;
    std::uint32_t seq = 0;
    std::string kind;
    while (std::chrono::steady_clock::now() < until) {
      // Keep to the rate: as many samples as the time since the start allows.
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto due = static_cast<std::uint64_t>(elapsed * rate);
      if (total >= due) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        continue;
      }
      {   // capture what the members send, to replay it
        lost::msg::TrailMsg t;
        lost::msg::TripEvent trip;
        fdds::SampleInfo info;
        while (p.trail_in->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK)
          if (info.valid_data && t.robot() != kSelf && attack.captured_trails.size() < 256) attack.captured_trails.push_back(t);
        while (p.trip_in->take_next_sample(&trip, &info) == ReturnCode_t::RETCODE_OK)
          if (info.valid_data && trip.robot() != kSelf && attack.captured_trips.size() < 256) attack.captured_trips.push_back(trip);
      }
      // A starved attacker falls behind its rate: it catches up in bursts of
      // at most a second's samples, so that it still stops at its time.
      for (const std::uint64_t burst_end = std::min(due, total + static_cast<std::uint64_t>(rate)); total < burst_end; ++total) {
        switch (attack.pick(4)) {
          case 0: { auto m = attack.trail(kind, seq++); p.trail->write(&m); break; }
          case 1: { auto m = attack.trip(kind); p.trip->write(&m); break; }
          case 2: { auto m = attack.status(kind); p.status->write(&m); break; }
          default: { auto m = attack.event(kind); p.event->write(&m); break; }
        }
        ++attack.sent[kind];
      }
    }
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& [k, n] : attack.sent) std::printf("lost_attack: sent %s %llu\n", k.c_str(), static_cast<unsigned long long>(n));
    std::printf("lost_attack: sent %llu samples in %.1f s (%.0f a second)\n", static_cast<unsigned long long>(total), took,
                total / took);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lost_attack: %s\n", e.what());
    return 2;
  }
  return 0;
}

#pragma once
// One DDS participant of a team, with the LOST topics and the endpoints a
// role needs. Its writers sit in the partition TEAM/TAG, TAG its own name's
// member_tag(), and its readers in TEAM/*: teams on one network stay apart,
// and a reader knows which member wrote each sample. With DDS Security the
// grants bind TAG to the certificate (lost-keys), so a writer's partition is
// its authenticated identity; take() tells the caller whether a trail, trip
// or status came from the robot it names, and the caller rejects it if not.
// Tags, not names, because a grant and a certificate cross the wire in the
// clear during the security handshake: no robot's name is readable there.
// A profile with static endpoint discovery gets the team's endpoints
// described instead (dds/static_discovery.hpp), and a writer's TAG is then
// its participant's. Every entity is created and checked in the
// constructor, which throws std::runtime_error naming what failed; the
// destructor deletes them all. QoS come from XML profiles, by name
// (deploy/dds/profiles.xml); the code holds none.
//
// Use: construct, then write*() from any one thread, and in the reading
// thread wait() on the readers followed by take*() until it returns false.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lost/msg/lost.h"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class DataWriter;
class DataReader;
class WaitSet;
}  // namespace eprosima::fastdds::dds

namespace lost::wire {
class Refusals;   // lost/wire/checked_type.hpp
}  // namespace lost::wire

namespace lost::dds {

struct ParticipantConfig {
  int domain = 0;
  std::string team = "lost";                        // a plain name (core::is_plain_name): the partitions' first part
  std::string profiles_file;                        // empty: FASTRTPS_DEFAULT_PROFILES_FILE or defaults
  std::string participant_profile = "lost_participant";
  // A plain name: what this participant publishes as (partition
  // TEAM/member_tag(TEAM, NAME)), and its participant name, for tools (the
  // tag instead, with security). A robot's is the robot's name; with
  // security, its enclave's (a grant allows its own partition only).
  std::string name = "lost";
  // "IPV4:PORT" of a Fast DDS discovery server (fastdds discovery -i 0), or
  // a list of servers (dds/discovery_servers.hpp): the participant becomes
  // their client, for networks without multicast. Empty: the profile's
  // discovery.
  std::string discovery_server;
  // Interface names or IPv4 addresses (dds/interfaces.hpp) the team's traffic
  // may use. Non-empty: the profile's transports give way to UDPv4 on exactly
  // these interfaces' addresses; the constructor throws naming an entry this
  // host lacks. Empty: the profile's transports.
  std::vector<std::string> interfaces;
  // An enclave of a lost-keys keystore (dds/security.hpp): DDS Security on,
  // from its files. The constructor throws ConfigError naming a file and the
  // reason when it is not whole and valid. Empty: no security.
  std::filesystem::path security_enclave = {};
};

// Which endpoints to create.
struct Endpoints {
  bool trail_writer = false, trail_reader = false;
  bool trip_writer = false, trip_reader = false;
  bool status_writer = false, status_reader = false;
  bool event_writer = false, event_reader = false;
};

// A member's pseudonym on the wire: 16 hex digits of SHA-256("TEAM/NAME").
// It names the member's partition and, with security, its certificate.
std::string member_tag(const std::string& team, const std::string& name);

class TeamParticipant {
 public:
  TeamParticipant(const ParticipantConfig& config, const Endpoints& endpoints);
  ~TeamParticipant();
  TeamParticipant(const TeamParticipant&) = delete;
  TeamParticipant& operator=(const TeamParticipant&) = delete;

  bool write(const msg::TrailMsg& m);
  bool write(const msg::TripEvent& m);
  bool write(const msg::AgentStatus& m);
  bool write(const msg::TaskEvent& m);

  // Blocks until a reader has data or the timeout passes; true if data may be there.
  bool wait(std::chrono::milliseconds timeout);
  // The next sample; *by_its_robot says whether its writer publishes as the
  // robot the sample names (its partition, as discovery announced it, is
  // TEAM/member_tag(TEAM, robot)).
  bool take(msg::TrailMsg& out, bool* by_its_robot = nullptr);
  bool take(msg::TripEvent& out, bool* by_its_robot = nullptr);
  bool take(msg::AgentStatus& out, bool* by_its_robot = nullptr);
  // The next Event; *writer_tag is its writer's TAG (member_tag() of the name
  // it publishes as), empty when discovery did not announce one.
  bool take(msg::TaskEvent& out, std::string* writer_tag = nullptr);

  // Samples of any topic whose bytes were not a sample of its type (dds/wire_types.hpp):
  // dropped before any take(), counted here.
  std::uint64_t undecodable() const;

  // Endpoints matched on lost/trail and lost/event (discovery done).
  int matched_trail_readers() const;
  int matched_trail_writers() const;
  int matched_event_readers() const;
  // Until every matched reader acknowledged what the event writer sent.
  bool wait_acknowledged(std::chrono::milliseconds timeout);

 private:
  struct Channel;
  class WriterTags;
  const wire::Refusals* refusals_[4] = {};   // the four topics' types
  template <class T, class Guid>
  bool take_from(Channel* channel, T& out, Guid& writer);
  template <class T>
  bool take_named(Channel* channel, T& out, bool* by_its_robot);
  void release();   // deletes every entity made so far (the destructor, or a constructor that failed)
  std::unique_ptr<WriterTags> writer_tags_;   // outlives participant_, whose listener it is
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::WaitSet* waitset_ = nullptr;
  Channel* trail_ = nullptr;
  Channel* trip_ = nullptr;
  Channel* status_ = nullptr;
  Channel* event_ = nullptr;
};

}  // namespace lost::dds

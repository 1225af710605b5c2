#pragma once
// One DDS participant on a team's partition, with the LOST topics and the
// endpoints a role needs. Every entity is created and checked in the
// constructor, which throws std::runtime_error naming what failed; the
// destructor deletes them all. QoS come from XML profiles, by name
// (deploy/dds/profiles.xml); the code holds none.
//
// Use: construct, then write*() from any one thread, and in the reading
// thread wait() on the readers followed by take*() until it returns false.
#include <chrono>
#include <filesystem>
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

namespace lost::dds {

struct ParticipantConfig {
  int domain = 0;
  std::string team = "lost";                        // the DDS partition
  std::string profiles_file;                        // empty: FASTRTPS_DEFAULT_PROFILES_FILE or defaults
  std::string participant_profile = "lost_participant";
  std::string name = "lost";                        // participant name, for tools
  // "IPV4:PORT" of a Fast DDS discovery server (fastdds discovery -i 0): the
  // participant becomes its client, for networks without multicast. Empty:
  // the profile's discovery.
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
  bool take(msg::TrailMsg& out);
  bool take(msg::TripEvent& out);
  bool take(msg::AgentStatus& out);
  bool take(msg::TaskEvent& out);

  // Endpoints matched on lost/trail and lost/event (discovery done).
  int matched_trail_readers() const;
  int matched_trail_writers() const;
  int matched_event_readers() const;
  // Until every matched reader acknowledged what the event writer sent.
  bool wait_acknowledged(std::chrono::milliseconds timeout);

 private:
  struct Channel;
  Channel* channel(const char* topic);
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

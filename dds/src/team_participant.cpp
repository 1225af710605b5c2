#include "lost/dds/team_participant.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <openssl/sha.h>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "lost/core/events.hpp"
#include "lost/dds/discovery_servers.hpp"
#include "lost/dds/interfaces.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/dds/security.hpp"
#include "lost/dds/static_discovery.hpp"
#include "lost/dds/wire_types.hpp"

namespace lost::dds {

namespace fdds = eprosima::fastdds::dds;
namespace fastdds = eprosima::fastdds;
namespace rtps = eprosima::fastrtps::rtps;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

struct TeamParticipant::Channel {
  fdds::Topic* topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
};

std::string member_tag(const std::string& team, const std::string& name) {
  const std::string text = team + "/" + name;
  unsigned char digest[SHA256_DIGEST_LENGTH];
  SHA256(reinterpret_cast<const unsigned char*>(text.data()), text.size(), digest);
  static const char* hex = "0123456789abcdef";
  std::string tag;
  for (int i = 0; i < 8; ++i) tag += {hex[digest[i] >> 4], hex[digest[i] & 15]};
  return tag;
}

// Each remote writer's TAG, from the partition TEAM/TAG that discovery
// announces, or with static discovery its participant's kMemberProperty
// (dds/static_discovery.hpp). Discovery calls it (its own thread) before it
// matches the writer to a reader, so a sample's writer is always known when
// the sample is taken.
class TeamParticipant::WriterTags : public fdds::DomainParticipantListener {
 public:
  WriterTags(std::string team, bool by_participant) : team_(std::move(team)), by_participant_(by_participant) {}
  // Static discovery announces a participant before any of its writers.
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (!by_participant_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto& prefix = info.info.m_guid.guidPrefix;
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT &&
        info.status != rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
      members_.erase(prefix);
      return;
    }
    for (const auto& property : info.info.m_properties)
      if (property.first() == kMemberProperty && core::is_plain_name(property.second())) {
        members_[prefix] = property.second();
        return;
      }
    members_.erase(prefix);
  }
  // A removed writer's tag stays a while: its last samples may still wait in
  // a reader (lost-ctl writes an Event and exits at once). GUIDs are never
  // reused, so only the count of kept ones needs a bound.
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    const rtps::GUID_t& guid = info.info.guid();
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      removed_.push_back(guid);
      if (removed_.size() > kKeptRemoved) {
        tags_.erase(removed_.front());
        removed_.pop_front();
      }
      return;
    }
    const auto tag = by_participant_ ? member(guid.guidPrefix) : tag_in(info.info);
    if (tag.empty()) tags_.erase(guid);
    else tags_[guid] = tag;
  }
  // Whether `writer` publishes as `robot` (its partition is TEAM/member_tag(TEAM, robot)).
  bool wrote_as(const rtps::GUID_t& writer, const std::string& robot) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = tags_.find(writer);
    return it != tags_.end() && it->second == member_tag(team_, robot);
  }
  std::string tag_of(const rtps::GUID_t& writer) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = tags_.find(writer);
    return it == tags_.end() ? std::string() : it->second;
  }

 private:
  // The TAG of the writer's one partition TEAM/TAG; empty for none, or for more than one.
  std::string tag_in(const rtps::WriterProxyData& writer) const {
    const std::string prefix = team_ + "/";
    std::string tag;
    for (const auto& p : writer.m_qos.m_partition.getNames()) {
      if (p.size() <= prefix.size() || p.compare(0, prefix.size(), prefix) != 0) continue;
      if (!tag.empty()) return {};
      tag = p.substr(prefix.size());
    }
    return core::is_plain_name(tag) ? tag : std::string();
  }
  std::string member(const rtps::GuidPrefix_t& participant) const {
    const auto it = members_.find(participant);
    return it == members_.end() ? std::string() : it->second;
  }
  static constexpr std::size_t kKeptRemoved = 1024;
  const std::string team_;
  const bool by_participant_;
  mutable std::mutex mutex_;
  std::map<rtps::GuidPrefix_t, std::string> members_;   // by_participant_ only
  std::map<rtps::GUID_t, std::string> tags_;
  std::deque<rtps::GUID_t> removed_;   // oldest first
};

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("DDS: " + what); }
// Client of the servers `list` names (discovery_servers.hpp); each one's GUID
// prefix is the one `fastdds discovery -i ID` gives server ID.
void use_discovery_servers(fdds::DomainParticipantQos& pqos, const std::string& list) {
  const auto servers = parse_discovery_servers(list);
  if (!servers) throw ConfigError("discovery server: " + servers.error().message);
  auto& discovery = pqos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.clear();
  for (const auto& s : *servers) {
    rtps::RemoteServerAttributes server;
    if (!rtps::get_server_client_default_guidPrefix(static_cast<int>(s.id), server.guidPrefix))
      throw ConfigError("discovery server " + std::to_string(s.id) + ": Fast DDS has no GUID prefix for that id");
    rtps::Locator_t locator;
    rtps::IPLocator::setIPv4(locator, s.ipv4);
    locator.port = s.port;
    server.metatrafficUnicastLocatorList.push_back(locator);
    discovery.m_DiscoveryServers.push_back(server);
  }
}
// UDPv4 on the whitelisted addresses only, in place of the profile's transports.
void use_interfaces(fdds::DomainParticipantQos& pqos, const std::vector<std::string>& entries) {
  const auto addresses = interface_whitelist(entries, host_ipv4_interfaces());
  if (!addresses) throw ConfigError("interfaces: " + addresses.error().message);
  auto udp = std::make_shared<fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = *addresses;
  pqos.transport().user_transports.clear();
  pqos.transport().user_transports.push_back(udp);
  pqos.transport().use_builtin_transports = false;
}
}  // namespace

TeamParticipant::TeamParticipant(const ParticipantConfig& config, const Endpoints& endpoints) {
  route_fastdds_log();
  if (!core::is_plain_name(config.team))
    throw ConfigError("team '" + config.team + "': 1 to 32 letters, digits, '_', '-' or '.'");
  if (!core::is_plain_name(config.name))
    throw ConfigError("participant name '" + config.name + "': 1 to 32 letters, digits, '_', '-' or '.'");
  if (auto why = check_profiles(config.profiles_file, config.participant_profile)) throw ConfigError(*why);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!config.profiles_file.empty() && factory->load_XML_profiles_file(config.profiles_file) != ReturnCode::RETCODE_OK)
    throw ConfigError("Fast DDS cannot load the QoS profiles in '" + config.profiles_file + "'");
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(config.participant_profile, pqos) != ReturnCode::RETCODE_OK)
    throw ConfigError("no participant profile '" + config.participant_profile + "'" +
                      (config.profiles_file.empty() ? " (no profiles file given: FASTRTPS_DEFAULT_PROFILES_FILE or --profiles)" : ""));
  pqos.name(config.security_enclave.empty() ? config.name : member_tag(config.team, config.name));
  if (!config.discovery_server.empty()) use_discovery_servers(pqos, config.discovery_server);
  if (!config.interfaces.empty()) use_interfaces(pqos, config.interfaces);
  if (!config.security_enclave.empty()) {
    if (auto why = check_enclave(config.security_enclave)) throw ConfigError(*why);
    const bool writes = endpoints.trail_writer || endpoints.trip_writer || endpoints.status_writer || endpoints.event_writer;
    if (writes && enclave_identity(config.security_enclave) != member_tag(config.team, config.name))
      throw ConfigError((config.security_enclave / "cert.pem").string() + ": not the identity of " + config.name +
                        " on team " + config.team + " (lost-keys add KEYSTORE " + config.name + " makes it)");
    secure_participant(pqos, config.security_enclave);
  }
  // The participant owns the types (TypeSupport); refusals_ reads their counts while it lives.
  auto checked = [&](auto* t, const Refusals*& refusals) {
    refusals = t;
    return fdds::TypeSupport(t);
  };
  fdds::TypeSupport types[] = {checked(new TrailMsgType(), refusals_[0]), checked(new TripEventType(), refusals_[1]),
                               checked(new AgentStatusType(), refusals_[2]), checked(new TaskEventType(), refusals_[3])};
  const std::vector<StaticTopic> topics = {
      {"lost/trail", types[0].get_type_name(), types[0]->m_isGetKeyDefined, "lost_trail_writer", "lost_trail_reader"},
      {"lost/trip", types[1].get_type_name(), types[1]->m_isGetKeyDefined, "lost_trip_writer", "lost_trip_reader"},
      {"lost/status", types[2].get_type_name(), types[2]->m_isGetKeyDefined, "lost_status_writer", "lost_status_reader"},
      {"lost/event", types[3].get_type_name(), types[3]->m_isGetKeyDefined, "lost_event_writer", "lost_event_reader"}};
  auto& discovery = pqos.wire_protocol().builtin.discovery_config;
  const bool static_edp = discovery.use_STATIC_EndpointDiscoveryProtocol;
  if (static_edp) {
    if (!config.security_enclave.empty() || discovery.discoveryProtocol != rtps::DiscoveryProtocol_t::SIMPLE)
      throw ConfigError("participant profile '" + config.participant_profile +
                        "': static endpoint discovery goes with neither DDS Security nor a discovery server");
    discovery.static_edp_xml_config(static_discovery_config(config.team, topics).c_str());
    pqos.properties().properties().emplace_back(kMemberProperty, member_tag(config.team, config.name), true);
  }
  writer_tags_ = std::make_unique<WriterTags>(config.team, static_edp);
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(config.domain), pqos, writer_tags_.get(),
                                             fdds::StatusMask::none());   // discovery only: the readers' data stays theirs
  if (participant_ == nullptr) fail("cannot create a participant on domain " + std::to_string(config.domain));

  try {
    for (auto& type : types)
      if (type.register_type(participant_) != ReturnCode::RETCODE_OK) fail("cannot register type " + type.get_type_name());

    // Write as TEAM/TAG, read all of TEAM/*: see the header.
    fdds::PublisherQos pub_qos = fdds::PUBLISHER_QOS_DEFAULT;
    pub_qos.partition().push_back((config.team + "/" + member_tag(config.team, config.name)).c_str());
    fdds::SubscriberQos sub_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    sub_qos.partition().push_back((config.team + "/*").c_str());
    publisher_ = participant_->create_publisher(pub_qos);
    subscriber_ = participant_->create_subscriber(sub_qos);
    if (publisher_ == nullptr || subscriber_ == nullptr) fail("cannot create publisher or subscriber");
    waitset_ = new fdds::WaitSet();

    // Each channel is in its slot before its entities are made: a failure
    // half-way leaves it to the destructor, like the rest.
    // With static discovery each endpoint carries its user id in the team's description.
    auto make = [&](Channel*& slot, std::size_t k, bool want_writer, bool want_reader) {
      const StaticTopic& t = topics[k];
      slot = new Channel();
      Channel* c = slot;
      c->topic = participant_->create_topic(t.name, t.type, fdds::TOPIC_QOS_DEFAULT);
      if (c->topic == nullptr) fail("cannot create topic " + t.name);
      if (want_writer) {
        fdds::DataWriterQos qos;
        if (publisher_->get_datawriter_qos_from_profile(t.writer_profile, qos) == ReturnCode::RETCODE_OK) {
          if (static_edp) qos.endpoint().user_defined_id = static_cast<std::int16_t>(static_writer_id(k));
          c->writer = publisher_->create_datawriter(c->topic, qos);
        }
        if (c->writer == nullptr) fail("cannot create a writer on " + t.name + " with profile " + t.writer_profile);
      }
      if (want_reader) {
        fdds::DataReaderQos qos;
        if (subscriber_->get_datareader_qos_from_profile(t.reader_profile, qos) == ReturnCode::RETCODE_OK) {
          if (static_edp) qos.endpoint().user_defined_id = static_cast<std::int16_t>(static_reader_id(k));
          c->reader = subscriber_->create_datareader(c->topic, qos);
        }
        if (c->reader == nullptr) fail("cannot create a reader on " + t.name + " with profile " + t.reader_profile);
        c->reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
        waitset_->attach_condition(c->reader->get_statuscondition());
      }
    };
    make(trail_, 0, endpoints.trail_writer, endpoints.trail_reader);
    make(trip_, 1, endpoints.trip_writer, endpoints.trip_reader);
    make(status_, 2, endpoints.status_writer, endpoints.status_reader);
    make(event_, 3, endpoints.event_writer, endpoints.event_reader);
  } catch (...) {
    release();
    throw;
  }
}

TeamParticipant::~TeamParticipant() { release(); }

void TeamParticipant::release() {
  for (Channel** c : {&trail_, &trip_, &status_, &event_}) {
    if (*c == nullptr) continue;
    if ((*c)->reader) {
      if (waitset_) waitset_->detach_condition((*c)->reader->get_statuscondition());
      subscriber_->delete_datareader((*c)->reader);
    }
    if ((*c)->writer) publisher_->delete_datawriter((*c)->writer);
    if ((*c)->topic) participant_->delete_topic((*c)->topic);
    delete *c;
    *c = nullptr;
  }
  delete waitset_;
  waitset_ = nullptr;
  if (participant_) {
    if (publisher_) participant_->delete_publisher(publisher_);
    if (subscriber_) participant_->delete_subscriber(subscriber_);
    publisher_ = nullptr;
    subscriber_ = nullptr;
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }
}

bool TeamParticipant::write(const msg::TrailMsg& m) {
  return trail_->writer && trail_->writer->write(const_cast<msg::TrailMsg*>(&m));
}
bool TeamParticipant::write(const msg::TripEvent& m) {
  return trip_->writer && trip_->writer->write(const_cast<msg::TripEvent*>(&m));
}
bool TeamParticipant::write(const msg::AgentStatus& m) {
  return status_->writer && status_->writer->write(const_cast<msg::AgentStatus*>(&m));
}
bool TeamParticipant::write(const msg::TaskEvent& m) {
  return event_->writer && event_->writer->write(const_cast<msg::TaskEvent*>(&m));
}

bool TeamParticipant::wait(std::chrono::milliseconds timeout) {
  fdds::ConditionSeq active;
  const auto seconds = static_cast<int32_t>(timeout.count() / 1000);
  const auto nanos = static_cast<uint32_t>((timeout.count() % 1000) * 1'000'000);
  return waitset_->wait(active, eprosima::fastrtps::Duration_t(seconds, nanos)) == ReturnCode::RETCODE_OK;
}

// The next valid sample, and its writer's GUID (Guid: rtps::GUID_t, which the header does not name).
template <class T, class Guid>
bool TeamParticipant::take_from(Channel* channel, T& out, Guid& writer) {
  if (channel->reader == nullptr) return false;
  fdds::SampleInfo info;
  while (channel->reader->take_next_sample(&out, &info) == ReturnCode::RETCODE_OK) {
    if (!info.valid_data) continue;   // skip disposal and unregistration notices
    writer = info.sample_identity.writer_guid();
    return true;
  }
  return false;
}
template <class T>
bool TeamParticipant::take_named(Channel* channel, T& out, bool* by_its_robot) {
  rtps::GUID_t writer;
  if (!take_from(channel, out, writer)) return false;
  if (by_its_robot) *by_its_robot = writer_tags_->wrote_as(writer, out.robot().to_string());
  return true;
}
bool TeamParticipant::take(msg::TrailMsg& out, bool* by_its_robot) { return take_named(trail_, out, by_its_robot); }
bool TeamParticipant::take(msg::TripEvent& out, bool* by_its_robot) { return take_named(trip_, out, by_its_robot); }
bool TeamParticipant::take(msg::AgentStatus& out, bool* by_its_robot) { return take_named(status_, out, by_its_robot); }
bool TeamParticipant::take(msg::TaskEvent& out, std::string* writer_tag) {
  rtps::GUID_t writer;
  if (!take_from(event_, out, writer)) return false;
  if (writer_tag) *writer_tag = writer_tags_->tag_of(writer);
  return true;
}

std::uint64_t TeamParticipant::undecodable() const {
  std::uint64_t n = 0;
  for (const Refusals* r : refusals_)
    if (r) n += r->refused();
  return n;
}

int TeamParticipant::matched_trail_readers() const {
  if (!trail_->writer) return 0;
  fdds::PublicationMatchedStatus s;
  trail_->writer->get_publication_matched_status(s);
  return s.current_count;
}

int TeamParticipant::matched_trail_writers() const {
  if (!trail_->reader) return 0;
  fdds::SubscriptionMatchedStatus s;
  trail_->reader->get_subscription_matched_status(s);
  return s.current_count;
}

int TeamParticipant::matched_event_readers() const {
  if (!event_->writer) return 0;
  fdds::PublicationMatchedStatus s;
  event_->writer->get_publication_matched_status(s);
  return s.current_count;
}

bool TeamParticipant::wait_acknowledged(std::chrono::milliseconds timeout) {
  if (!event_->writer) return false;
  const auto seconds = static_cast<int32_t>(timeout.count() / 1000);
  const auto nanos = static_cast<uint32_t>((timeout.count() % 1000) * 1'000'000);
  return event_->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds, nanos)) ==
         ReturnCode::RETCODE_OK;
}

}  // namespace lost::dds

// dds.interfaces reaches the transport: a participant restricted to some
// interfaces announces locators on their addresses only, whatever its
// profile's transports, and an interface this host lacks is an error.
// Everything here stays on loopback.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "lost/dds/interfaces.hpp"
#include "lost/dds/team_participant.hpp"

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
constexpr int kDomain = 60;

// A loopback participant that records the unicast addresses every discovered
// participant announces, by participant name.
struct LocatorWatch : fdds::DomainParticipantListener {
  std::mutex mutex;
  std::map<std::string, std::set<std::string>> announced;
  fdds::DomainParticipant* participant = nullptr;

  LocatorWatch() {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_XML_profiles_file(LOST_DDS_PROFILES);
    fdds::DomainParticipantQos qos;
    factory->get_participant_qos_from_profile("lost_participant_local", qos);
    qos.name("watch");
    participant = factory->create_participant(kDomain, qos, this);
  }
  ~LocatorWatch() override { fdds::DomainParticipantFactory::get_instance()->delete_participant(participant); }

  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    std::lock_guard<std::mutex> lock(mutex);
    auto& out = announced[info.info.m_participantName.to_string()];
    for (const auto& l : info.info.metatraffic_locators.unicast) out.insert(rtps::IPLocator::ip_to_string(l));
    for (const auto& l : info.info.default_locators.unicast) out.insert(rtps::IPLocator::ip_to_string(l));
  }
  std::optional<std::set<std::string>> addresses_of(const std::string& name, std::chrono::seconds limit = 10s) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = announced.find(name); it != announced.end()) return it->second;
      }
      std::this_thread::sleep_for(20ms);
    }
    return std::nullopt;
  }
};

lost::dds::ParticipantConfig restricted(const std::string& name, std::vector<std::string> interfaces) {
  // The profile alone would use every interface of the host; the interfaces key overrides it.
  return lost::dds::ParticipantConfig{kDomain, "if-team", LOST_DDS_PROFILES, "lost_participant", name, {}, std::move(interfaces)};
}
lost::dds::Endpoints trail_writer() { lost::dds::Endpoints e; e.trail_writer = true; return e; }
}  // namespace

TEST(Interfaces, ARestrictedParticipantAnnouncesOnlyItsInterfacesAddresses) {
  ASSERT_NE(lost::dds::host_ipv4_interfaces().size(), 0u);
  LocatorWatch watch;
  ASSERT_NE(watch.participant, nullptr);
  lost::dds::TeamParticipant by_name(restricted("by-name", {"lo"}), trail_writer());
  lost::dds::TeamParticipant by_address(restricted("by-address", {"127.0.0.1"}), trail_writer());
  for (const char* name : {"by-name", "by-address"}) {
    const auto addresses = watch.addresses_of(name);
    ASSERT_TRUE(addresses.has_value()) << name << " was not discovered on loopback";
    EXPECT_EQ(*addresses, (std::set<std::string>{"127.0.0.1"})) << name;
  }
}

TEST(Interfaces, AnInterfaceThisHostLacksIsAnErrorNamingIt) {
  for (const std::string entry : {"nosuchif0", "203.0.113.77"}) {
    try {
      lost::dds::TeamParticipant p(restricted("missing", {entry}), trail_writer());
      FAIL() << "constructed on " << entry;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("interfaces: '" + entry + "'"), std::string::npos) << e.what();
    }
  }
}

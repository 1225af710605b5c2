#pragma once
// Static endpoint discovery for a team: a participant profile whose
// <discovery_config> has <EDP>STATIC</EDP> skips the endpoint discovery
// protocol (SEDP). Every member has the same few endpoints, so one
// description of them (this document) tells each participant what a
// newly discovered one holds: a trail writer and reader match as soon as
// participant discovery (SPDP) has found the other, with no reliable
// exchange per pair of endpoints. At 100 agents on one host, that exchange
// is what kept them from hearing each other for half a minute
// (docs/experiments.md).
//
// What a member publishes as cannot come from a partition then (the
// description names TEAM/* for every remote writer), so each participant
// announces its member tag as the participant property kMemberProperty,
// and a writer's tag is its participant's. That is as strong as a
// partition without DDS Security (both are the sender's own word).
// TeamParticipant refuses static discovery with security or a discovery
// server, and replaces any static_edp_xml_config the profile has. Teams on
// one domain are not kept apart by partition either: a reader matches
// another team's writers, and take() reports their samples as not by their
// robot, which callers reject. Give each team its own domain.
#include <cstdint>
#include <string>
#include <vector>

namespace lost::dds {

inline constexpr const char* kMemberProperty = "lost.member";

// One topic of the team and the profiles its writer and reader are made
// with. Its writer carries user id 2k + 1 and its reader 2k + 2, k its
// place in the list, in every member.
struct StaticTopic {
  std::string name, type;
  bool keyed = false;
  std::string writer_profile, reader_profile;
};
inline std::uint16_t static_writer_id(std::size_t k) { return static_cast<std::uint16_t>(2 * k + 1); }
inline std::uint16_t static_reader_id(std::size_t k) { return static_cast<std::uint16_t>(2 * k + 2); }

// "data://<staticdiscovery>..." describing a writer and a reader of each
// topic in team TEAM's partitions, with the reliability and durability of
// their profiles (loaded into Fast DDS before the call). Throws ConfigError
// naming a profile that is not loaded.
std::string static_discovery_config(const std::string& team, const std::vector<StaticTopic>& topics);

}  // namespace lost::dds

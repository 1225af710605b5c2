#pragma once
// Where a tool finds the team it attaches to, besides its own options:
//   - the QoS profiles, when no --profiles is given;
//   - a run of deploy/lost-team, by its folder: lost-team writes
//     <out>/run.yaml with the domain, team, profiles and participant profile
//     it gave every process, and `--run <out>` reads them back.
#include <filesystem>
#include <optional>
#include <string>

#include "lost/dds/team_participant.hpp"

namespace lost::dds {

// The QoS profiles a tool uses, and why that file (for the log at start).
struct FoundProfiles {
  std::string path;   // "": none found (Fast DDS's own lookup; the tool's profile check then names it)
  std::string from;   // "--profiles", "FASTRTPS_DEFAULT_PROFILES_FILE", "the source tree", "installed", "none found"
};
// `given` when not empty; else FASTRTPS_DEFAULT_PROFILES_FILE; else the first
// that exists of <exe>/../../deploy/dds/profiles.xml (a build tree's binary
// in build/bin beside the source tree's deploy/), <exe>/../share/lost/dds/
// profiles.xml (installed under a prefix) and /usr/share/lost/dds/profiles.xml.
FoundProfiles find_profiles(const std::string& given);

// run.yaml: "key: value" lines, written by lost-team:
//   domain: 101
//   team: lost
//   profiles: /abs/path/profiles.xml
//   participant_profile: lost_participant_local
//   discovery_server: ""
//   keystore: /abs/path/keys     (lost-team --secure; optional)
// Fills those fields of `config`, or names the file and line that is wrong.
// A keystore sets config.security_enclave to KEYSTORE/enclaves: the tool
// appends its own enclave's name (security_from_keystore below).
std::optional<std::string> read_run_folder(const std::filesystem::path& dir, ParticipantConfig& config);

// The tools' --keystore DIR [--enclave NAME]: DIR/enclaves/NAME, or, with no
// --keystore, a run folder's KEYSTORE/enclaves plus NAME. `enclave` is the
// tool's default (monitor, operator) unless --enclave gave one.
std::filesystem::path security_enclave_of(const std::string& keystore, const std::string& enclave,
                                          const std::filesystem::path& from_run);

}  // namespace lost::dds

#pragma once
// The edge of the Fast DDS XML profiles: checked before Fast DDS reads them,
// so that a missing file, bad XML or a misspelt profile name is one clear
// line (naming the file, and the profiles it has) rather than Fast DDS's own
// parser output and a bare "cannot load".
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lost::dds {

// A participant or endpoint setting that cannot work: the user's to fix (tools exit 2).
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The profile_name of every <participant> in the file, or why the file is unusable.
struct ProfileNames {
  std::vector<std::string> participants;
  std::string error;   // empty: the file is readable, well-formed XML
};
ProfileNames participant_profiles(const std::string& file);

// Why `participant_profile` cannot be had from `file` (empty file: only
// FASTRTPS_DEFAULT_PROFILES_FILE or Fast DDS's defaults, not checked here), or nothing.
std::optional<std::string> check_profiles(const std::string& file, const std::string& participant_profile);

// Fast DDS's own log goes through spdlog, in the one format: errors only (its
// warnings name every other team's partitions). Its coloured console
// consumer is removed. Idempotent.
void route_fastdds_log();

}  // namespace lost::dds

#include "lost/dds/run_folder.hpp"

#include <cstdlib>
#include <fstream>
#include <utility>

#include "lost/dds/discovery_servers.hpp"


namespace lost::dds {

namespace {
std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}
std::string trimmed(std::string s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  s = a == std::string::npos ? "" : s.substr(a, b - a + 1);
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    s = s.substr(1, s.size() - 2);
  return s;
}
}  // namespace

FoundProfiles find_profiles(const std::string& given) {
  if (!given.empty()) return {given, "--profiles"};
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env)
    return {env, "FASTRTPS_DEFAULT_PROFILES_FILE"};
  const auto exe = executable_dir();
  if (exe.empty()) return {"", "none found"};
  const std::pair<std::filesystem::path, const char*> candidates[] = {
      {exe / "../../deploy/dds/profiles.xml", "the source tree"},
      {exe / "../share/lost/dds/profiles.xml", "installed"},
      {"/usr/share/lost/dds/profiles.xml", "installed"}};
  for (const auto& [candidate, from] : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return {std::filesystem::weakly_canonical(candidate, ec).string(), from};
  }
  return {"", "none found"};
}

std::optional<std::string> read_run_folder(const std::filesystem::path& dir, ParticipantConfig& config) {
  const auto file = dir / "run.yaml";
  std::ifstream in(file);
  if (!in) return "cannot read " + file.string() + " (is " + dir.string() + " the --out folder of a lost-team run?)";
  std::string line;
  int number = 0;
  bool have_domain = false, have_team = false;
  while (std::getline(in, line)) {
    ++number;
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    const auto colon = line.find(':');
    const std::string where = file.string() + ":" + std::to_string(number);
    if (colon == std::string::npos) return where + ": expected 'key: value'";
    const std::string key = trimmed(line.substr(0, colon)), value = trimmed(line.substr(colon + 1));
    if (key == "domain") {
      char* end = nullptr;
      const long d = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || d < 0 || d > 232) return where + ": domain must be in [0, 232]";
      config.domain = static_cast<int>(d);
      have_domain = true;
    } else if (key == "team") {
      if (value.empty() || value.size() > 64) return where + ": team must be 1 to 64 characters";
      config.team = value;
      have_team = true;
    } else if (key == "profiles") {
      config.profiles_file = value;
    } else if (key == "participant_profile") {
      if (value.empty()) return where + ": participant_profile is empty";
      config.participant_profile = value;
    } else if (key == "discovery_server") {
      if (!value.empty())
        if (const auto servers = parse_discovery_servers(value); !servers)
          return where + ": discovery_server " + servers.error().message;
      config.discovery_server = value;
    } else if (key == "keystore") {   // lost-team --secure: the tool takes its own enclave of it
      config.security_enclave = value.empty() ? std::filesystem::path{} : std::filesystem::path(value) / "enclaves";
    } else {
      return where + ": unknown key '" + key + "'";
    }
  }
  if (!have_domain || !have_team) return file.string() + ": needs domain and team";
  return std::nullopt;
}

std::filesystem::path security_enclave_of(const std::string& keystore, const std::string& enclave,
                                          const std::filesystem::path& from_run) {
  if (!keystore.empty()) return std::filesystem::path(keystore) / "enclaves" / enclave;
  if (!from_run.empty()) return from_run / enclave;
  return {};
}

}  // namespace lost::dds

#include "lost/dds/profiles.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>

namespace lost::dds {

namespace {
void collect(const tinyxml2::XMLElement* e, std::vector<std::string>& out) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "participant" && e->Attribute("profile_name")) out.emplace_back(e->Attribute("profile_name"));
    collect(e->FirstChildElement(), out);
  }
}

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    const char* category = entry.context.category ? entry.context.category : "";
    if (entry.kind == eprosima::fastdds::dds::Log::Kind::Error)
      spdlog::error("Fast DDS [{}]: {}", category, entry.message);
    else if (entry.kind == eprosima::fastdds::dds::Log::Kind::Warning)
      spdlog::warn("Fast DDS [{}]: {}", category, entry.message);
    else
      spdlog::debug("Fast DDS [{}]: {}", category, entry.message);
  }
};
}  // namespace

ProfileNames participant_profiles(const std::string& file) {
  ProfileNames names;
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError rc = doc.LoadFile(file.c_str());
  if (rc == tinyxml2::XML_ERROR_FILE_NOT_FOUND || rc == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    names.error = "cannot open the QoS profiles file '" + file + "'";
    return names;
  }
  if (rc != tinyxml2::XML_SUCCESS) {
    names.error = "the QoS profiles file '" + file + "' is not valid XML (line " + std::to_string(doc.ErrorLineNum()) +
                  ": " + doc.ErrorName() + ")";
    return names;
  }
  collect(doc.RootElement(), names.participants);
  return names;
}

std::optional<std::string> check_profiles(const std::string& file, const std::string& participant_profile) {
  if (file.empty()) return std::nullopt;
  const ProfileNames names = participant_profiles(file);
  if (!names.error.empty()) return names.error;
  if (std::find(names.participants.begin(), names.participants.end(), participant_profile) != names.participants.end())
    return std::nullopt;
  std::string list;
  for (const auto& n : names.participants) list += (list.empty() ? "" : ", ") + n;
  return "no participant profile '" + participant_profile + "' in '" + file + "' (it has: " + (list.empty() ? "none" : list) + ")";
}

void route_fastdds_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    using eprosima::fastdds::dds::Log;
    Log::ClearConsumers();
    Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
    Log::SetVerbosity(Log::Kind::Error);   // its warnings include every other team's partitions: noise
    // Fast DDS logs from a thread of its own, which may still be writing at
    // exit: stop it before spdlog's registry goes. Handlers registered after
    // a static was made run before it is destroyed, so make the registry first.
    spdlog::default_logger_raw();
    std::atexit([] {
      Log::Flush();
      Log::KillThread();
    });
  });
}

}  // namespace lost::dds

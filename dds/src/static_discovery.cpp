#include "lost/dds/static_discovery.hpp"

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <sstream>

#include "lost/dds/profiles.hpp"

namespace lost::dds {

namespace xml = eprosima::fastrtps::xmlparser;
namespace fastrtps = eprosima::fastrtps;

namespace {
struct EndpointQos {
  bool reliable = false;
  bool transient_local = false;
};

// The reliability and durability of a loaded data writer or reader profile.
template <class Attributes>
EndpointQos qos_of(const std::string& profile, const char* kind,
                   xml::XMLP_ret (*fill)(const std::string&, Attributes&, bool)) {
  Attributes a;
  if (fill(profile, a, false) != xml::XMLP_ret::XML_OK)
    throw ConfigError(std::string("static discovery: no data ") + kind + " profile '" + profile + "' is loaded");
  return {a.qos.m_reliability.kind == fastrtps::RELIABLE_RELIABILITY_QOS,
          a.qos.m_durability.kind == fastrtps::TRANSIENT_LOCAL_DURABILITY_QOS};
}
EndpointQos writer_qos(const std::string& profile) {
  return qos_of<fastrtps::PublisherAttributes>(profile, "writer", &xml::XMLProfileManager::fillPublisherAttributes);
}
EndpointQos reader_qos(const std::string& profile) {
  return qos_of<fastrtps::SubscriberAttributes>(profile, "reader", &xml::XMLProfileManager::fillSubscriberAttributes);
}

void endpoint(std::ostringstream& out, const char* kind, std::uint16_t id, const StaticTopic& topic, const EndpointQos& qos,
              const std::string& partition) {
  out << "<" << kind << "><userId>" << id << "</userId><topicName>" << topic.name << "</topicName><topicDataType>"
      << topic.type << "</topicDataType><topicKind>" << (topic.keyed ? "WITH_KEY" : "NO_KEY") << "</topicKind>"
      << "<reliabilityQos>" << (qos.reliable ? "RELIABLE" : "BEST_EFFORT") << "_RELIABILITY_QOS</reliabilityQos>"
      << "<durabilityQos>" << (qos.transient_local ? "TRANSIENT_LOCAL" : "VOLATILE") << "_DURABILITY_QOS</durabilityQos>"
      << "<partitionQos>" << partition << "</partitionQos></" << kind << ">";
}
}  // namespace

std::string static_discovery_config(const std::string& team, const std::vector<StaticTopic>& topics) {
  // Names are plain (core::is_plain_name) and types are generated: nothing here needs XML escaping.
  std::ostringstream out;
  out << "data://<staticdiscovery><participant><name>" << team << "</name>";
  for (std::size_t k = 0; k < topics.size(); ++k) {
    endpoint(out, "writer", static_writer_id(k), topics[k], writer_qos(topics[k].writer_profile), team + "/*");
    endpoint(out, "reader", static_reader_id(k), topics[k], reader_qos(topics[k].reader_profile), team + "/*");
  }
  out << "</participant></staticdiscovery>";
  return out.str();
}

}  // namespace lost::dds

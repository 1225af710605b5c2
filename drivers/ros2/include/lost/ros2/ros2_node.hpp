#pragma once
// One DDS participant on a robot's ROS 2 graph (the domain is ROS_DOMAIN_ID),
// with the topics and endpoints a role asks for. The ROS 2 driver and
// lost-rosbot are its two roles, on opposite ends of the same topics.
//
// Every entity is created and checked when asked for, and a failure throws
// std::runtime_error naming the topic and the profile; the destructor
// deletes them all. QoS come from the XML profiles by name (ros2_* in
// deploy/dds/profiles.xml); the code holds none. Readers are attached to one
// WaitSet: a reading thread wait()s and then take()s each reader until empty.
//
// ROS 2's conventions (rmw_fastrtps, Humble and Jazzy): the DDS topic is "rt"
// + the full ROS name, the type name is <pkg>::msg::dds_::<Name>_ (the
// generated types in lost/ros2/*.h carry exactly these), plain CDR.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class WaitSet;
}  // namespace eprosima::fastdds::dds

namespace lost::ros2 {

struct NodeConfig {
  int domain = 0;                                  // ROS_DOMAIN_ID
  std::string profiles_file;                       // empty: FASTRTPS_DEFAULT_PROFILES_FILE or defaults
  std::string participant_profile = "ros2_participant";
  std::string name = "lost";                       // participant name, as ROS tools list it
};

class Ros2Node {
 public:
  using Writer = eprosima::fastdds::dds::DataWriter;
  using Reader = eprosima::fastdds::dds::DataReader;

  explicit Ros2Node(const NodeConfig& config);
  ~Ros2Node();
  Ros2Node(const Ros2Node&) = delete;
  Ros2Node& operator=(const Ros2Node&) = delete;

  // `type` is a generated PubSubType (new'd; the node owns it once registered).
  Writer* add_writer(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type, const std::string& profile);
  Reader* add_reader(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type, const std::string& profile);

  // Blocks until a reader has data or the timeout passes; true if data may be there.
  bool wait(std::chrono::milliseconds timeout);

  template <class T>
  static bool take(Reader* reader, T& out) {
    if (reader == nullptr) return false;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&out, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) return true;
    return false;
  }
  template <class T>
  static bool write(Writer* writer, const T& sample) {
    return writer != nullptr && writer->write(const_cast<T*>(&sample));
  }
  static int matched(const Writer* writer);
  static int matched(const Reader* reader);

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TopicDataType* type);
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::WaitSet* waitset_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<Writer*> writers_;
  std::vector<Reader*> readers_;
};

}  // namespace lost::ros2

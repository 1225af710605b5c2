#include "lost/ros2/ros2_node.hpp"

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <stdexcept>

namespace lost::ros2 {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("ROS 2 DDS: " + what); }
}  // namespace

Ros2Node::Ros2Node(const NodeConfig& config) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!config.profiles_file.empty() && factory->load_XML_profiles_file(config.profiles_file) != ReturnCode::RETCODE_OK)
    fail("cannot load QoS profiles from '" + config.profiles_file + "'");
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(config.participant_profile, pqos) != ReturnCode::RETCODE_OK)
    fail("no participant profile '" + config.participant_profile + "'");
  pqos.name(config.name);
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(config.domain), pqos);
  if (participant_ == nullptr) fail("cannot create a participant on ROS domain " + std::to_string(config.domain));
  // ROS 2 publishers and subscriptions carry no partition: the default publisher and subscriber.
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  waitset_ = new fdds::WaitSet();
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    this->~Ros2Node();
    fail("cannot create a publisher or a subscriber");
  }
}

Ros2Node::~Ros2Node() {
  for (Reader* r : readers_) {
    waitset_->detach_condition(r->get_statuscondition());
    subscriber_->delete_datareader(r);
  }
  readers_.clear();
  for (Writer* w : writers_) publisher_->delete_datawriter(w);
  writers_.clear();
  delete waitset_;
  waitset_ = nullptr;
  if (participant_) {
    for (auto& [name, t] : topics_) participant_->delete_topic(t);
    topics_.clear();
    if (publisher_) participant_->delete_publisher(publisher_);
    if (subscriber_) participant_->delete_subscriber(subscriber_);
    publisher_ = nullptr;
    subscriber_ = nullptr;
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }
}

fdds::Topic* Ros2Node::topic(const std::string& name, fdds::TopicDataType* type) {
  fdds::TypeSupport support(type);   // owns `type` from here
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != support.get_type_name())
      fail("topic " + name + " is already " + it->second->get_type_name() + ", not " + support.get_type_name());
    return it->second;
  }
  if (participant_->find_type(support.get_type_name()).empty() && support.register_type(participant_) != ReturnCode::RETCODE_OK)
    fail("cannot register type " + support.get_type_name());
  fdds::Topic* t = participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) fail("cannot create topic " + name);
  topics_.emplace(name, t);
  return t;
}

Ros2Node::Writer* Ros2Node::add_writer(const std::string& name, fdds::TopicDataType* type, const std::string& profile) {
  Writer* w = publisher_->create_datawriter_with_profile(topic(name, type), profile);
  if (w == nullptr) fail("cannot create a writer on " + name + " with profile " + profile);
  writers_.push_back(w);
  return w;
}

Ros2Node::Reader* Ros2Node::add_reader(const std::string& name, fdds::TopicDataType* type, const std::string& profile) {
  Reader* r = subscriber_->create_datareader_with_profile(topic(name, type), profile);
  if (r == nullptr) fail("cannot create a reader on " + name + " with profile " + profile);
  r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset_->attach_condition(r->get_statuscondition());
  readers_.push_back(r);
  return r;
}

bool Ros2Node::wait(std::chrono::milliseconds timeout) {
  fdds::ConditionSeq active;
  const auto seconds = static_cast<int32_t>(timeout.count() / 1000);
  const auto nanos = static_cast<uint32_t>((timeout.count() % 1000) * 1'000'000);
  return waitset_->wait(active, eprosima::fastrtps::Duration_t(seconds, nanos)) == ReturnCode::RETCODE_OK;
}

int Ros2Node::matched(const Writer* writer) {
  if (writer == nullptr) return 0;
  fdds::PublicationMatchedStatus s;
  const_cast<Writer*>(writer)->get_publication_matched_status(s);
  return s.current_count;
}

int Ros2Node::matched(const Reader* reader) {
  if (reader == nullptr) return 0;
  fdds::SubscriptionMatchedStatus s;
  const_cast<Reader*>(reader)->get_subscription_matched_status(s);
  return s.current_count;
}

}  // namespace lost::ros2

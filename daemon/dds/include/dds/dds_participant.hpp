// DdsParticipant: one Fast DDS participant with graspd's topics, and the QoS of each topic —
// shared by graspd's adapter and graspctl, so that both ends agree on names, types and QoS
// (docs/dds.md):
//
//   topic            type                  QoS
//   graspd/goal      graspd::GraspGoal     reliable, volatile, keep-all, at most 64 samples
//   graspd/command   graspd::GraspCommand  reliable, volatile, keep-all, at most 64 samples
//   graspd/status    graspd::GraspStatus   best-effort, volatile, keep-last 1
//   graspd/plan      graspd::GraspPlan     reliable, transient-local, keep-last 1
//   graspd/forces    graspd::GraspForces   reliable, volatile, keep-last 4
//   graspd/refusal   graspd::GraspRefusal  reliable, volatile, keep-last 64
//   graspd/result    graspd::GraspResult   reliable, volatile, keep-last 64
//   graspd/object_pose  graspd::ObjectPoseSample  best-effort, volatile, keep-last 1
//
// Goals and commands are keep-all on both ends: a full reader turns a sample away and the
// writer sends it again (nothing is overwritten unread), and a writer whose 64 samples are not
// yet acknowledged blocks its write up to 100 ms, then fails (the sender sees it).
//
// Transport: local to the machine by default — shared memory, plus UDPv4 on the loopback
// interface only, discovery by unicast to 127.0.0.1 (no multicast needed). Named interfaces
// (dds.interfaces) add their IPv4 addresses and the standard multicast discovery.
// Security (docs/dds.md, "Security"): with TransportSettings::security given, the participant
// uses Fast DDS's builtin plugins — PKI-DH authentication, Access-Permissions, AES-GCM-GMAC —
// with those files, on every transport; the governance and permissions decide who is admitted
// and who may read and write each topic. A participant the permissions do not allow on the
// domain is refused at construction, and a reader or writer they do not allow at its creation.
// Only standard QoS; nothing vendor-only. Lifecycle only: construction may block and throws
// std::runtime_error naming the domain or interface; readers and writers never throw.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "config/dds_security_files.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class DataWriter;
}  // namespace eprosima::fastdds::dds

namespace graspd::dds {

enum class Topic : std::uint8_t { Goal, Command, Status, Plan, Forces, Refusal, Result, ObjectPose };

const char* topicName(Topic topic);  // "graspd/goal", …
const char* typeName(Topic topic);   // "graspd::GraspGoal", …

struct TransportSettings {
  int domain = 0;                       // 0 … 232
  std::vector<std::string> interfaces;  // empty: shared memory and loopback only
  config::DdsSecurityFiles security;    // empty: no DDS Security
};

// An interface's IPv4 address ("eth0" → "192.168.1.5"); throws naming the interface when it
// does not exist or has no IPv4 address.
std::string interfaceAddress(const std::string& name);

// "DDS Security: this participant may not write graspd/goal (…)": what a secured participant
// says when its permissions refuse it a reader or writer.
std::string notPermitted(const char* action, Topic topic);

// The topic's QoS as the table above says (writers and readers alike).
struct TopicQos {
  bool reliable = true;
  bool transient_local = false;
  int depth = 1;          // keep-last depth, or with keep_all the most samples held
  bool keep_all = false;
};
TopicQos topicQos(Topic topic);

class DdsParticipant {
 public:
  // Throws std::runtime_error naming the domain (a participant Fast DDS refused) or interface.
  DdsParticipant(const TransportSettings& settings, const std::string& name);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic's writer and reader, with its QoS (created once each; throws if refused).
  eprosima::fastdds::dds::DataWriter& writer(Topic topic);
  eprosima::fastdds::dds::DataReader& reader(Topic topic);
  // Matched remote endpoints of our writer / reader on the topic.
  int matchedReaders(Topic topic);
  int matchedWriters(Topic topic);
  // Samples of the topic's reader gone for good (lost) and turned away while it was full
  // (rejected), since it was created.
  std::uint64_t samplesLost(Topic topic);
  std::uint64_t samplesRejected(Topic topic);
  int domain() const { return domain_; }
  bool secured() const { return secured_; }

 private:
  eprosima::fastdds::dds::Topic& topic(Topic topic);

  int domain_ = 0;
  bool secured_ = false;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;
  std::vector<eprosima::fastdds::dds::DataWriter*> writers_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
};

// Takes the next valid sample of the reader into out (false when none is waiting; samples
// that only announce a writer's disposal are skipped). Never throws.
template <typename T>
bool takeNext(eprosima::fastdds::dds::DataReader& reader, T& out) {
  eprosima::fastdds::dds::SampleInfo info;
  while (reader.take_next_sample(&out, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    if (info.valid_data) return true;
  return false;
}

// Waits up to `seconds` for an unread sample.
bool waitForData(eprosima::fastdds::dds::DataReader& reader, double seconds);

}  // namespace graspd::dds

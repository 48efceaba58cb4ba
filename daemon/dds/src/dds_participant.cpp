// graspd's participant, topics and QoS; see dds_participant.hpp.
#include "dds/dds_participant.hpp"

#include <ifaddrs.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include <array>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "graspdPubSubTypes.h"

namespace graspd::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr std::size_t kTopics = 8;
// Participants on one machine find each other by unicast to 127.0.0.1 on the ports of these
// many participant ids (graspd, its clients and tests at once).
constexpr std::uint32_t kLocalParticipants = 32;

std::size_t index(Topic t) { return static_cast<std::size_t>(t); }

fdds::TypeSupport typeSupport(Topic t) {
  switch (t) {
    case Topic::Goal: return fdds::TypeSupport(new graspd::GraspGoalPubSubType());
    case Topic::Command: return fdds::TypeSupport(new graspd::GraspCommandPubSubType());
    case Topic::Status: return fdds::TypeSupport(new graspd::GraspStatusPubSubType());
    case Topic::Plan: return fdds::TypeSupport(new graspd::GraspPlanPubSubType());
    case Topic::Forces: return fdds::TypeSupport(new graspd::GraspForcesPubSubType());
    case Topic::Refusal: return fdds::TypeSupport(new graspd::GraspRefusalPubSubType());
    case Topic::Result: return fdds::TypeSupport(new graspd::GraspResultPubSubType());
    case Topic::ObjectPose: return fdds::TypeSupport(new graspd::ObjectPoseSamplePubSubType());
  }
  return fdds::TypeSupport(new graspd::GraspStatusPubSubType());
}

eprosima::fastrtps::rtps::Locator_t loopback() {
  eprosima::fastrtps::rtps::Locator_t l;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(l, 127, 0, 0, 1);
  return l;
}

// The builtin plugins of OMG DDS Security 1.1 with the participant's files (Fast DDS's property
// names; values are file: URIs).
void addSecurity(fdds::DomainParticipantQos& q, const config::DdsSecurityFiles& f) {
  auto& p = q.properties().properties();
  const auto file = [](const std::string& path) { return "file://" + path; };  // file:// and the absolute path
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(f.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f.certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(f.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

fdds::DomainParticipantQos participantQos(const TransportSettings& s, const std::string& name) {
  fdds::DomainParticipantQos q;
  q.name(name);
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = kLocalParticipants;
  for (const std::string& i : s.interfaces) udp->interfaceWhiteList.push_back(interfaceAddress(i));
  q.transport().user_transports.push_back(udp);
  q.wire_protocol().builtin.initialPeersList.push_back(loopback());
  // Loopback alone: discovery by unicast only. With named interfaces the default multicast
  // discovery stays on, so that other machines on them find graspd.
  if (s.interfaces.empty()) q.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopback());
  if (s.security.enabled()) addSecurity(q, s.security);
  return q;
}

template <typename Qos>
void applyQos(Qos& q, Topic t) {
  const TopicQos tq = topicQos(t);
  q.reliability().kind = tq.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = tq.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = tq.keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = tq.depth;
  if (tq.keep_all) {
    q.resource_limits().max_samples = tq.depth;
    q.resource_limits().max_instances = 1;
    q.resource_limits().max_samples_per_instance = tq.depth;
    q.resource_limits().allocated_samples = tq.depth;
  }
}

}  // namespace

const char* topicName(Topic t) {
  static constexpr std::array<const char*, kTopics> kNames{"graspd/goal", "graspd/command", "graspd/status",
                                                          "graspd/plan", "graspd/forces", "graspd/refusal",
                                                          "graspd/result", "graspd/object_pose"};
  return kNames[index(t)];
}

const char* typeName(Topic t) {
  static constexpr std::array<const char*, kTopics> kNames{"graspd::GraspGoal", "graspd::GraspCommand",
                                                          "graspd::GraspStatus", "graspd::GraspPlan",
                                                          "graspd::GraspForces", "graspd::GraspRefusal",
                                                          "graspd::GraspResult", "graspd::ObjectPoseSample"};
  return kNames[index(t)];
}

TopicQos topicQos(Topic t) {
  switch (t) {
    case Topic::Goal:
    case Topic::Command: return {true, false, 64, true};
    case Topic::Status: return {false, false, 1};
    case Topic::Plan: return {true, true, 1};
    case Topic::Forces: return {true, false, 4};
    case Topic::Refusal:
    case Topic::Result: return {true, false, 64};
    // Best-effort: a reader so matches a perception node's writer of either reliability; only
    // the newest pose counts, so a lost one is replaced by the next.
    case Topic::ObjectPose: return {false, false, 1};
  }
  return {};
}

std::string notPermitted(const char* action, Topic t) {
  return std::string("DDS Security: this participant may not ") + action + " " + topicName(t) +
         " (its grant in the permissions document does not allow it: docs/dds.md, \"Security\", lists each role's)";
}

std::string interfaceAddress(const std::string& name) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) throw std::runtime_error("dds.interfaces: cannot list the network interfaces");
  std::string address;
  bool exists = false;
  for (ifaddrs* a = list; a != nullptr; a = a->ifa_next) {
    if (a->ifa_name == nullptr || name != a->ifa_name) continue;
    exists = true;
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    std::array<char, INET_ADDRSTRLEN> text{};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text.data(), text.size()) != nullptr) address = text.data();
    break;
  }
  freeifaddrs(list);
  if (!exists) throw std::runtime_error("dds.interfaces: no network interface named \"" + name + "\"");
  if (address.empty()) throw std::runtime_error("dds.interfaces: \"" + name + "\" has no IPv4 address");
  return address;
}

DdsParticipant::DdsParticipant(const TransportSettings& settings, const std::string& name)
    : domain_(settings.domain), secured_(settings.security.enabled()), topics_(kTopics, nullptr), writers_(kTopics, nullptr), readers_(kTopics, nullptr) {
  if (settings.domain < 0 || settings.domain > 232)
    throw std::runtime_error("dds.domain: expected 0 … 232, got " + std::to_string(settings.domain));
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(settings.domain), participantQos(settings, name));
  if (participant_ == nullptr && secured_)
    throw std::runtime_error("DDS Security: no participant on domain " + std::to_string(settings.domain) + " with the certificate '" +
                             settings.security.certificate +
                             "' (Fast DDS's messages above say why: a certificate or document not signed by its CA, "
                             "expired, or no grant for this certificate's subject on this domain)");
  if (participant_ == nullptr)
    throw std::runtime_error("DDS: no participant on domain " + std::to_string(settings.domain) +
                             " (Fast DDS refused it; see its messages above)");
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw std::runtime_error("DDS: no publisher or subscriber on domain " + std::to_string(settings.domain));
  }
}

DdsParticipant::~DdsParticipant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic& DdsParticipant::topic(Topic t) {
  fdds::Topic*& slot = topics_[index(t)];
  if (slot != nullptr) return *slot;
  fdds::TypeSupport type = typeSupport(t);
  if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error(std::string("DDS: cannot register ") + typeName(t));
  slot = participant_->create_topic(topicName(t), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (slot == nullptr && secured_) throw std::runtime_error(notPermitted("read or write", t));
  if (slot == nullptr) throw std::runtime_error(std::string("DDS: cannot create the topic ") + topicName(t));
  return *slot;
}

fdds::DataWriter& DdsParticipant::writer(Topic t) {
  fdds::DataWriter*& slot = writers_[index(t)];
  if (slot != nullptr) return *slot;
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  applyQos(q, t);
  slot = publisher_->create_datawriter(&topic(t), q);
  if (slot == nullptr && secured_) throw std::runtime_error(notPermitted("write", t));
  if (slot == nullptr) throw std::runtime_error(std::string("DDS: cannot create a writer of ") + topicName(t));
  return *slot;
}

fdds::DataReader& DdsParticipant::reader(Topic t) {
  fdds::DataReader*& slot = readers_[index(t)];
  if (slot != nullptr) return *slot;
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  applyQos(q, t);
  slot = subscriber_->create_datareader(&topic(t), q);
  if (slot == nullptr && secured_) throw std::runtime_error(notPermitted("read", t));
  if (slot == nullptr) throw std::runtime_error(std::string("DDS: cannot create a reader of ") + topicName(t));
  return *slot;
}

int DdsParticipant::matchedReaders(Topic t) {
  fdds::PublicationMatchedStatus s;
  if (writers_[index(t)] == nullptr || writers_[index(t)]->get_publication_matched_status(s) !=
                                           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return 0;
  return s.current_count;
}

int DdsParticipant::matchedWriters(Topic t) {
  fdds::SubscriptionMatchedStatus s;
  if (readers_[index(t)] == nullptr || readers_[index(t)]->get_subscription_matched_status(s) !=
                                           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return 0;
  return s.current_count;
}

std::uint64_t DdsParticipant::samplesLost(Topic t) {
  fdds::SampleLostStatus s;
  if (readers_[index(t)] == nullptr ||
      readers_[index(t)]->get_sample_lost_status(s) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return 0;
  return static_cast<std::uint64_t>(s.total_count);
}

std::uint64_t DdsParticipant::samplesRejected(Topic t) {
  fdds::SampleRejectedStatus s;
  if (readers_[index(t)] == nullptr ||
      readers_[index(t)]->get_sample_rejected_status(s) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return 0;
  return static_cast<std::uint64_t>(s.total_count);
}

bool waitForData(fdds::DataReader& reader, double seconds) {
  const auto s = static_cast<std::int32_t>(seconds);
  const auto ns = static_cast<std::uint32_t>((seconds - s) * 1e9);
  return reader.wait_for_unread_message(eprosima::fastrtps::Duration_t(s, ns));
}

}  // namespace graspd::dds

#include "hw/dds_participant.h"

#include <sstream>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <stdexcept>

namespace t2m::hw {
namespace {

void AddProperty(dds::DomainParticipantQos& qos, const std::string& name,
                 const std::string& value) {
  qos.properties().properties().emplace_back(name, value);
}

std::string FileUri(const std::string& path) { return "file://" + path; }

}  // namespace

DdsParticipant::DdsParticipant(const DdsParams& params, const std::string& name)
    : params_(params) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  if (params.shared_memory)
    qos.transport().user_transports.push_back(
        std::make_shared<SharedMemTransportDescriptor>());
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  if (params.loopback_only) {
    udp->interfaceWhiteList.push_back("127.0.0.1");
    // Discovery by unicast to this host's well-known ports: loopback
    // carries no multicast.
    eprosima::fastrtps::rtps::Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  qos.transport().user_transports.push_back(udp);
  const SecurityParams& s = params.security;
  if (s.enabled) {
    const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
    const std::string ac = "dds.sec.access.builtin.Access-Permissions.";
    AddProperty(qos, "dds.sec.auth.plugin", "builtin.PKI-DH");
    AddProperty(qos, pki + "identity_ca", FileUri(s.identity_ca));
    AddProperty(qos, pki + "identity_certificate",
                FileUri(s.identity_certificate));
    AddProperty(qos, pki + "private_key", FileUri(s.private_key));
    AddProperty(qos, "dds.sec.access.plugin", "builtin.Access-Permissions");
    AddProperty(qos, ac + "permissions_ca", FileUri(s.permissions_ca));
    AddProperty(qos, ac + "governance", FileUri(s.governance));
    AddProperty(qos, ac + "permissions", FileUri(s.permissions));
    AddProperty(qos, "dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  participant_ =
      dds::DomainParticipantFactory::get_instance()->create_participant(
          params.domain_id, qos);
  if (!participant_)
    throw std::runtime_error(
        "DDS: cannot create participant '" + name + "' on domain " +
        std::to_string(params.domain_id) +
        (s.enabled ? " (security on: check the certificates, key and the "
                     "signed governance/permissions files)"
                   : ""));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
    throw std::runtime_error("DDS: cannot create publisher/subscriber");
  }
}

DdsParticipant::~DdsParticipant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(
      participant_);
}

dds::Topic* DdsParticipant::MakeTopic(const std::string& name,
                                      const std::string& type) {
  dds::Topic* topic =
      participant_->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("DDS: cannot create topic " + name);
  return topic;
}

std::string WriterIdText(const WriterId& id) {
  std::ostringstream text;
  text << id;
  return text.str();
}

}  // namespace t2m::hw

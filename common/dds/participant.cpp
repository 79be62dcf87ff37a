#include "common/dds/participant.hpp"

#include <arpa/inet.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <tuple>

#include "common/dds/qos_profiles.hpp"
#include "common/dds/security.hpp"

namespace indisim::dds {

using namespace eprosima::fastdds::dds;

namespace {

std::string session_partition(std::uint32_t session) {
  if (session == 0) return "indisim-*";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "indisim-%08x", session);
  return buffer;
}

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

bool is_ipv4(const std::string& text) {
  in_addr address{};
  return inet_pton(AF_INET, text.c_str(), &address) == 1;
}

Locator_t udp_locator(const std::string& address, std::uint32_t port) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, address);
  locator.port = port;
  return locator;
}

// Well-known metatraffic unicast port of participant `id` on `domain` (RTPS 2.2 section 9.6.1.1:
// PB + DG * domain + d1 + PG * id with PB 7400, DG 250, d1 10, PG 2).
std::uint32_t metatraffic_unicast_port(int domain, int id) {
  return 7400 + 250 * static_cast<std::uint32_t>(domain) + 10 + 2 * static_cast<std::uint32_t>(id);
}

void apply_discovery(DomainParticipantQos& qos, const Discovery& discovery, int domain) {
  auto& builtin = qos.wire_protocol().builtin;
  if (!discovery.peers.empty()) {
    // Metatraffic on unicast only (a UDPv4 locator without address and port: every interface, the
    // well-known port), announced to every peer and to this host (its other processes).
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    Locator_t any;
    any.kind = LOCATOR_KIND_UDPv4;
    builtin.metatrafficUnicastLocatorList.push_back(any);
    std::vector<std::string> hosts = discovery.peers;
    hosts.emplace_back("127.0.0.1");
    for (const auto& host : hosts) {
      for (int id = 0; id < kPeerParticipantIds; ++id)
        builtin.initialPeersList.push_back(udp_locator(host, metatraffic_unicast_port(domain, id)));
    }
  }
  if (!discovery.server_address.empty()) {
    builtin.discovery_config.discoveryProtocol =
        eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    // Server id 0: the GUID prefix `fastdds discovery -i 0` takes.
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(
        udp_locator(discovery.server_address, discovery.server_port));
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
}

}  // namespace

std::vector<std::string> parse_peers(const std::string& text) {
  std::vector<std::string> peers;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string peer = text.substr(begin, end - begin);
    if (!is_ipv4(peer))
      throw std::invalid_argument("'" + peer + "' is not an IPv4 address (expected IP[,IP...])");
    peers.push_back(peer);
    begin = end + 1;
  }
  return peers;
}

std::pair<std::string, std::uint16_t> parse_discovery_server(const std::string& text) {
  const auto colon = text.rfind(':');
  const std::string address = text.substr(0, colon);
  if (colon == std::string::npos || !is_ipv4(address))
    throw std::invalid_argument("'" + text + "' is not IP:PORT with an IPv4 address");
  const std::string port = text.substr(colon + 1);
  const bool digits =
      !port.empty() && port.size() <= 5 &&
      std::all_of(port.begin(), port.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!digits || std::stoi(port) < 1 || std::stoi(port) > 65535)
    throw std::invalid_argument("'" + text + "': the port must be 1..65535");
  return {address, static_cast<std::uint16_t>(std::stoi(port))};
}

Discovery discovery_from_environment() {
  Discovery discovery;
  const char* peers = std::getenv(kPeersVariable);
  const char* server = std::getenv(kDiscoveryServerVariable);
  const bool with_peers = peers != nullptr && *peers != '\0';
  const bool with_server = server != nullptr && *server != '\0';
  if (with_peers && with_server) {
    throw std::invalid_argument(std::string("set ") + kPeersVariable + " or " +
                                kDiscoveryServerVariable + ", not both");
  }
  try {
    if (with_peers) discovery.peers = parse_peers(peers);
    if (with_server) {
      std::tie(discovery.server_address, discovery.server_port) = parse_discovery_server(server);
    }
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(
        std::string(with_peers ? kPeersVariable : kDiscoveryServerVariable) + ": " + error.what());
  }
  return discovery;
}

double lease_for_heartbeat_timeout(double heartbeat_s) {
  return heartbeat_s + 1.0;
}

void set_lease_for(double heartbeat_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", lease_for_heartbeat_timeout(heartbeat_s));
  setenv(kLeaseVariable, text, 1);
}

std::optional<double> lease_from_environment() {
  const char* text = std::getenv(kLeaseVariable);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const double lease = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(lease) || lease <= 0) {
    throw std::invalid_argument(std::string(kLeaseVariable) + ": '" + text +
                                "' is not a positive number of seconds");
  }
  return lease;
}

std::optional<int> test_loss_from_environment() {
  const char* text = std::getenv(kTestLossVariable);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long percent = std::strtol(text, &end, 10);
  if (*end != '\0' || percent < 1 || percent > 100) {
    throw std::invalid_argument(std::string(kTestLossVariable) + ": '" + text +
                                "' is not a whole percentage from 1 to 100");
  }
  return static_cast<int>(percent);
}

void load_qos_profiles() {
  static std::once_flag once;
  static std::string error;
  std::call_once(once, [] {
    // A stray DEFAULT_FASTRTPS_PROFILES.xml in the working directory must never change the QoS.
    setenv("SKIP_DEFAULT_XML", "1", 1);
    auto* factory = DomainParticipantFactory::get_instance();
    const char* file = std::getenv("INDISIM_QOS_FILE");
    ReturnCode_t result;
    if (file != nullptr && *file != '\0') {
      result = factory->load_XML_profiles_file(file);
      if (result != ReturnCode_t::RETCODE_OK)
        error = std::string("cannot load QoS profiles ") + file;
    } else {
      result = factory->load_XML_profiles_string(kQosProfilesXml, sizeof(kQosProfilesXml) - 1);
      if (result != ReturnCode_t::RETCODE_OK) error = "cannot load the built-in QoS profiles";
    }
  });
  if (!error.empty()) throw std::runtime_error(error);
}

std::string topic_name_of(const std::string& type_name) {
  std::string out;
  for (std::size_t i = 0; i < type_name.size(); ++i) {
    const char c = type_name[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

Participant::Participant(const ParticipantOptions& options, const std::string& partition)
    : local_only_(options.local_only),
      partition_(partition.empty() ? session_partition(options.session) : partition) {
  load_qos_profiles();
  register_type_objects();
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("indisim_participant", qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("the QoS profiles have no participant profile indisim_participant");
  }
  apply_discovery(qos, discovery_from_environment(), options.domain);
  std::optional<SecurityFiles> security;
  if (const auto dir = security_dir_from_environment()) {
    security = security_files(*dir, security_role(options.name));
    verify_security_files(*security);
    apply_security(qos, *security);
    // Fast DDS delivers within a process only between GUIDs that say they are of the same
    // process, and authentication replaces that part of the GUID by the certificate's hash: secure
    // samples always cross the transport, where the best-effort "step_local" profile could lose
    // them, so secure participants keep the reliable "step" profile.
    local_only_ = false;
  }
  if (const auto loss = test_loss_from_environment()) {
    auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
    const auto percent = static_cast<std::uint8_t>(*loss);
    lossy->dropDataMessagesPercentage = percent;
    lossy->dropDataFragMessagesPercentage = percent;
    lossy->dropHeartbeatMessagesPercentage = percent;
    lossy->dropAckNackMessagesPercentage = percent;
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports = {lossy};
  }
  if (security) serialize_discovery_traffic(qos, options.domain);
  if (const auto lease = lease_from_environment()) {
    qos.wire_protocol().builtin.discovery_config.leaseDuration =
        eprosima::fastrtps::Duration_t(*lease);
  }
  participant_ = factory->create_participant(static_cast<DomainId_t>(options.domain), qos);
  if (participant_ == nullptr && security) {
    throw SecurityError(security->certificate.parent_path(),
                        "Fast DDS refused to create a secure participant with these files (its "
                        "log above says why)");
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create the DDS participant on domain " +
                             std::to_string(options.domain));
  }
  const std::string& name = partition_;
  PublisherQos publisher_qos = PUBLISHER_QOS_DEFAULT;
  publisher_qos.partition().push_back(name.c_str());
  publisher_ = participant_->create_publisher(publisher_qos);
  SubscriberQos subscriber_qos = SUBSCRIBER_QOS_DEFAULT;
  subscriber_qos.partition().push_back(name.c_str());
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create the DDS publisher or subscriber");
  }
  if (security) verify_participant_security(*participant_, *publisher_, *security);
}

std::string format_participant_id(const ParticipantId& id) {
  std::string out;
  char byte[4];
  for (std::size_t i = 0; i < ParticipantId::size; ++i) {
    std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : ".%02x", static_cast<unsigned>(id.value[i]));
    out += byte;
  }
  return out;
}

ParticipantId Participant::id() const {
  return participant_->guid().guidPrefix;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* Participant::topic(TypeSupport type) {
  const std::string type_name = type.get_type_name();
  const std::string name = topic_name_of(type_name);
  if (auto found = topics_.find(name); found != topics_.end()) return found->second;
  // Discovery announces neither the type object nor the XTypes 1.3 type information: a Fast DDS 2.9
  // participant whose own types carry no type object (the fast-discovery-server tool, any other
  // Fast DDS program) dereferences a null pointer when it discovers an endpoint announcing one
  // (TypeIdentifier::_d), and Eclipse Cyclone DDS 0.10 finds Fast DDS 2.9's encoding of the type
  // information invalid and drops the whole endpoint (docs/PROTOCOL.md). The type objects stay
  // registered in this process, for `indisim echo`.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register DDS type " + type_name);
  }
  Topic* topic = participant_->create_topic(name, type_name, TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + name);
  topics_[name] = topic;
  return topic;
}

std::string Participant::profile_for(const std::string& profile) const {
  return local_only_ && profile == "step" ? "step_local" : profile;
}

DataWriter* Participant::create_writer(Topic* topic, const std::string& profile) {
  DataWriter* writer = publisher_->create_datawriter_with_profile(topic, profile_for(profile));
  if (writer == nullptr) {
    throw std::runtime_error("cannot create DDS writer on " + topic->get_name() + " with profile " +
                             profile);
  }
  return writer;
}

DataReader* Participant::create_reader(Topic* topic, const std::string& profile,
                                       DataReaderListener* listener) {
  DataReader* reader = subscriber_->create_datareader_with_profile(
      topic, profile_for(profile), listener,
      StatusMask::data_available() << StatusMask::subscription_matched());
  if (reader == nullptr) {
    throw std::runtime_error("cannot create DDS reader on " + topic->get_name() + " with profile " +
                             profile);
  }
  return reader;
}

LocalChannel* Participant::local_channel(Topic* topic, const std::string& profile) {
  if (!local_only_ || profile != "step") return nullptr;
  return &dds::local_channel(partition_, topic->get_name());
}

void Participant::delete_reader(DataReader* reader) {
  if (reader == nullptr) return;
  reader->set_listener(nullptr);
  subscriber_->delete_datareader(reader);
}

}  // namespace indisim::dds

#include "common/dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <memory>
#include <mutex>

#include "idl/ComponentStatusPubSubTypes.h"

namespace indisim::dds {
namespace fs = std::filesystem;

const std::vector<RoleGrant>& role_grants() {
  // Each line: what the participants of that role write, then what they read (plant/node,
  // sensors/node, controller/node, orchestrator/node, orchestrator/batch,
  // orchestrator/swap_client).
  static const std::vector<RoleGrant> grants = {
      {"orchestrator",
       {"run_control", "step_grant", "run_summary", "swap_decision", "lane_result"},
       {"truth_frames", "measurement_frames", "actuator_commands", "component_status",
        "swap_request", "lane_order"}},
      {"plant",
       {"truth_frames", "component_status"},
       {"run_control", "step_grant", "actuator_commands"}},
      {"sensors", {"measurement_frames", "component_status"}, {"run_control", "truth_frames"}},
      {"controller",
       {"actuator_commands", "component_status"},
       {"run_control", "measurement_frames"}},
      {"swap", {"swap_request"}, {"swap_decision"}},
      {"batch", {"lane_request", "lane_order"}, {"worker_offer", "lane_state", "lane_result"}},
      {"worker", {"worker_offer", "lane_state"}, {"lane_request"}},
      // `indisim echo` (orchestrator/cli/echo_command.cpp) observes any topic and writes none.
      {"echo",
       {},
       {"run_control", "step_grant", "run_summary", "swap_decision", "truth_frames",
        "measurement_frames", "actuator_commands", "component_status", "swap_request",
        "lane_request", "worker_offer", "lane_state", "lane_order", "lane_result"}},
  };
  return grants;
}

const RoleGrant& role_grant(std::string_view role) {
  for (const auto& grant : role_grants()) {
    if (grant.role == role) return grant;
  }
  throw std::invalid_argument("no security role '" + std::string(role) + "'");
}

std::string_view security_role(std::string_view participant_name) {
  return participant_name.substr(0, participant_name.find(':'));
}

std::string role_subject(std::string_view role, std::string_view host) {
  return "CN=" + std::string(role) + "." + std::string(host) + ",O=indisim";
}

SecurityFiles security_files(const fs::path& dir, std::string_view role) {
  const fs::path base = fs::absolute(dir);
  const std::string name(role);
  return {base / "identity_ca.pem", base / "permissions_ca.pem", base / "governance.p7s",
          base / "permissions.p7s", base / (name + ".pem"),      base / (name + ".key")};
}

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "unknown OpenSSL error";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

Bio open_file(const fs::path& file) {
  std::error_code error;
  if (!fs::is_regular_file(file, error)) throw SecurityError(file, "missing");
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) throw SecurityError(file, "cannot be read");
  return bio;
}

std::string time_text(const ASN1_TIME* time) {
  Bio bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), time);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

std::string subject_of(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// A PEM certificate valid now.
Cert load_certificate(const fs::path& file) {
  Bio bio = open_file(file);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) throw SecurityError(file, "not a PEM certificate (" + openssl_error() + ")");
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) <= 0)
    throw SecurityError(file, "expired on " + time_text(X509_get0_notAfter(cert.get())));
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0)
    throw SecurityError(file, "not valid before " + time_text(X509_get0_notBefore(cert.get())));
  return cert;
}

Store store_of(X509* ca) {
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1)
    throw std::runtime_error("OpenSSL cannot build a certificate store: " + openssl_error());
  return store;
}

void verify_issued_by(X509* cert, const fs::path& cert_file, X509* ca, const fs::path& ca_file) {
  Store store = store_of(ca);
  StoreContext context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), cert, nullptr) != 1)
    throw std::runtime_error("OpenSSL cannot verify certificates: " + openssl_error());
  if (X509_verify_cert(context.get()) != 1) {
    throw SecurityError(cert_file,
                        std::string("not issued by ") + ca_file.string() + " (" +
                            X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())) +
                            ")");
  }
}

// The content of an S/MIME document whose signature verifies with the certificate `ca`.
std::string verified_content(const fs::path& file, X509* ca, const fs::path& ca_file) {
  Bio bio = open_file(file);
  BIO* content_raw = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content_raw));
  Bio content(content_raw);
  if (!p7) throw SecurityError(file, "not an S/MIME signed document (" + openssl_error() + ")");
  Store store = store_of(ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    throw SecurityError(file, "its signature does not verify with " + ca_file.string() + " (" +
                                  openssl_error() + ")");
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

}  // namespace

VerifiedIdentity verify_security_files(const SecurityFiles& files) {
  ERR_clear_error();
  const Cert identity_ca = load_certificate(files.identity_ca);
  const Cert permissions_ca = load_certificate(files.permissions_ca);
  const Cert cert = load_certificate(files.certificate);
  verify_issued_by(cert.get(), files.certificate, identity_ca.get(), files.identity_ca);
  {
    Bio bio = open_file(files.private_key);
    Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key)
      throw SecurityError(files.private_key, "not a PEM private key (" + openssl_error() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1)
      throw SecurityError(files.private_key,
                          "does not belong to the certificate " + files.certificate.string());
  }
  const std::string governance =
      verified_content(files.governance, permissions_ca.get(), files.permissions_ca);
  if (governance.find("<domain_access_rules>") == std::string::npos)
    throw SecurityError(files.governance, "has no <domain_access_rules>");
  const std::string permissions =
      verified_content(files.permissions, permissions_ca.get(), files.permissions_ca);
  const std::string subject = subject_of(cert.get());
  if (permissions.find("<subject_name>" + subject + "</subject_name>") == std::string::npos)
    throw SecurityError(files.permissions, "grants nothing to " + subject);
  return {subject, time_text(X509_get0_notAfter(cert.get()))};
}

std::optional<fs::path> security_dir_from_environment() {
  const char* dir = std::getenv(kSecurityDirVariable);
  if (dir == nullptr || *dir == '\0') return std::nullopt;
  return fs::path(dir);
}

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files) {
  auto uri = [](const fs::path& file) { return "file://" + file.string(); };
  auto& properties = qos.properties().properties();
  const std::pair<std::string, std::string> table[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : table) properties.emplace_back(name, value);
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
}

namespace {

using eprosima::fastdds::rtps::ChainingTransport;
using eprosima::fastdds::rtps::ChainingTransportDescriptor;
using eprosima::fastdds::rtps::TransportDescriptorInterface;
using eprosima::fastdds::rtps::TransportInterface;
using eprosima::fastdds::rtps::TransportReceiverInterface;

// Fast DDS 2.9.1 (the Debian 12 package) matches the handshake endpoints of a newly discovered
// participant, and after authentication its key exchange endpoints, through one temporary proxy
// per kind that every thread of the participant shares (SecurityManager::match_builtin_endpoints
// and match_builtin_key_exchange_endpoints; 2.9.2 gives each call its own, eProsima/Fast-DDS#3373).
// A participant discovers others on two receive threads, the multicast one (announcements) and the
// unicast one (announcements sent to it directly, handshake messages). When both match a
// different participant at once, both can match the GUID the later one wrote: the stateless reader
// of the first then never accepts that participant's handshake replies, its request is resent
// every second and answered every time, and the pair stays unauthenticated for good, so the run
// ends "did not become ready". A lock per participant around each received discovery datagram
// makes those threads take turns, which is all the fix changes. User data keeps its own thread.
class SerialDiscoveryTransport : public ChainingTransport {
 public:
  SerialDiscoveryTransport(const ChainingTransportDescriptor& descriptor, int domain)
      : ChainingTransport(descriptor), domain_(domain) {}

  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin,
            eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low_sender_resource->send(buffer, size, begin, end, timeout);
  }

  TransportDescriptorInterface* get_configuration() override {
    return low_level_transport_->get_configuration();
  }

  void receive(TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override {
    if (is_user_data_port(local.port)) {
      next_receiver->OnDataReceived(buffer, size, local, remote);
      return;
    }
    std::lock_guard lock(discovery_);
    next_receiver->OnDataReceived(buffer, size, local, remote);
  }

 private:
  // The RTPS well-known ports (RTPS 2.2 section 9.6.1.1, Fast DDS's defaults): from PB + DG *
  // domain with PB 7400, DG 250, the metatraffic multicast port is at offset 0 and participant i's
  // metatraffic unicast port at 10 + 2 i, its user data ports at 1 (multicast) and 11 + 2 i.
  bool is_user_data_port(std::uint32_t port) const {
    const std::uint32_t base = 7400 + 250 * static_cast<std::uint32_t>(domain_);
    return port > base && (port - base) % 2 == 1;
  }

  int domain_;
  std::mutex discovery_;
};

struct SerialDiscoveryDescriptor : ChainingTransportDescriptor {
  SerialDiscoveryDescriptor(std::shared_ptr<TransportDescriptorInterface> low_level, int domain)
      : ChainingTransportDescriptor(std::move(low_level)), domain(domain) {}
  TransportInterface* create_transport() const override {
    return new SerialDiscoveryTransport(*this, domain);
  }
  int domain;
};

}  // namespace

void serialize_discovery_traffic(eprosima::fastdds::dds::DomainParticipantQos& qos, int domain) {
  for (auto& transport : qos.transport().user_transports)
    transport = std::make_shared<SerialDiscoveryDescriptor>(transport, domain);
}

void verify_participant_security(eprosima::fastdds::dds::DomainParticipant& participant,
                                 eprosima::fastdds::dds::Publisher& publisher,
                                 const SecurityFiles& files) {
  // Authentication: the plugin replaces the first 47 bits of the GUID prefix by the SHA-256 of the
  // certificate's subject name (DDS-Security 1.1 section 9.3.3, as Fast DDS's PKI-DH does).
  Bio bio = open_file(files.certificate);
  const Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!cert || X509_NAME_digest(X509_get_subject_name(cert.get()), EVP_sha256(), md, &length) != 1)
    throw SecurityError(files.certificate, "cannot hash its subject name");
  const auto& prefix = participant.guid().guidPrefix.value;
  bool derived = prefix[0] == (0x80 | (md[0] >> 1));
  for (int i = 1; i < 6; ++i) {
    derived = derived && prefix[i] == static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  }
  if (!derived) {
    throw SecurityError(files.certificate,
                        "the participant did not authenticate with it: Fast DDS runs without the "
                        "authentication plugin (a security property it does not know?)");
  }
  // Access control: a topic that no grant names must be refused. Fast DDS logs that expected
  // refusal as three errors: the log has no consumer meanwhile (the default one comes back).
  using eprosima::fastdds::dds::Log;
  static std::mutex probing;
  std::lock_guard lock(probing);
  Log::Flush();
  Log::ClearConsumers();
  struct RestoreLog {
    ~RestoreLog() {
      Log::Flush();
      Log::RegisterConsumer(std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>());
    }
  } restore;
  eprosima::fastdds::dds::TypeSupport type(new ComponentStatusPubSubType());
  if (type.register_type(&participant) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot register DDS type " + type.get_type_name());
  auto* topic = participant.create_topic("indisim_security_probe", type.get_type_name(),
                                         eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create the security probe topic");
  auto* writer = publisher.create_datawriter(topic, eprosima::fastdds::dds::DATAWRITER_QOS_DEFAULT);
  const bool refused = writer == nullptr;
  if (!refused) publisher.delete_datawriter(writer);
  participant.delete_topic(topic);
  if (!refused) {
    throw SecurityError(files.permissions,
                        "the participant is not under access control: Fast DDS runs without the "
                        "access control plugin (a security property it does not know?)");
  }
}

}  // namespace indisim::dds

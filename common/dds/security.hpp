// DDS-Security for the participants of a process (docs/security.md): PKI-DH authentication, access
// control by a governance and a permissions document signed by a permissions CA, AES-GCM-GMAC
// protection of discovery, liveliness and user data, with the builtin plugins of Fast DDS 2.9.
//
// A security directory (`indisim pki init` writes one per host) holds, with fixed names:
//   identity_ca.pem, permissions_ca.pem       the two CA certificates
//   governance.p7s, permissions.p7s           the documents, S/MIME-signed by the permissions CA
//   <role>.pem, <role>.key                    each role's certificate (issued by the identity CA)
// A process is secure when kSecurityDirVariable names such a directory (`--secure DIR` sets it, so
// the children of `run`, `batch` and `node worker` inherit it). Everything is checked before use
// and once more on the created participant; any failure throws SecurityError naming the file: Fast
// DDS itself runs without protection when a property name is wrong, and says so nowhere.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantQos;
class Publisher;
}  // namespace eprosima::fastdds::dds

namespace indisim::dds {

/// The security directory of this process and of its children.
inline constexpr char kSecurityDirVariable[] = "INDISIM_SECURITY_DIR";

/// What each role may publish and subscribe: the permissions `indisim pki init` grants, derived
/// from the topics each participant of the code writes and reads (topic names: topic_name_of).
struct RoleGrant {
  std::string_view role;
  std::vector<std::string_view> publish;
  std::vector<std::string_view> subscribe;
};
const std::vector<RoleGrant>& role_grants();
/// The grant of `role`; throws std::invalid_argument for a role that has none.
const RoleGrant& role_grant(std::string_view role);

/// The security role of a participant name: "controller:NAME" -> "controller", else the name.
std::string_view security_role(std::string_view participant_name);

/// The subject of the certificate of `role` on `host` (RFC 2253 order, as DDS-Security compares).
std::string role_subject(std::string_view role, std::string_view host);

/// A bad, missing, expired or unverifiable security file (exit 2).
class SecurityError : public std::runtime_error {
 public:
  SecurityError(const std::filesystem::path& file, const std::string& reason)
      : std::runtime_error(file.string() + ": " + reason) {}
};

struct SecurityFiles {
  std::filesystem::path identity_ca, permissions_ca, governance, permissions, certificate,
      private_key;
};
/// The files of `role` in security directory `dir` (absolute paths).
SecurityFiles security_files(const std::filesystem::path& dir, std::string_view role);

/// What verify_security_files found: the certificate's subject and when it expires.
struct VerifiedIdentity {
  std::string subject;    // RFC 2253
  std::string not_after;  // as openssl prints it
};
/// Checks what Fast DDS would accept or silently weaken: every file exists and parses; no
/// certificate is expired or not yet valid; the role's certificate is issued by the identity CA
/// and matches its private key; both documents carry an S/MIME signature of the permissions CA
/// over their content; the permissions grant the certificate's subject. Throws SecurityError
/// naming the first file that fails and why.
VerifiedIdentity verify_security_files(const SecurityFiles& files);

/// The security directory from kSecurityDirVariable, or nullopt (not secure).
std::optional<std::filesystem::path> security_dir_from_environment();

/// Adds the plugin properties for `files` to `qos` and restricts its transports to UDPv4 (shared
/// memory is not used by secure participants: docs/security.md says why).
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

/// Wraps each user transport of `qos` (a participant on DDS domain `domain`) so that the
/// participant handles its discovery traffic (metatraffic) on one thread at a time: Fast DDS 2.9.1
/// can leave a pair of secure participants unauthenticated for ever when two of its receive
/// threads discover participants at once (security.cpp says how). For secure participants, after
/// every other transport choice.
void serialize_discovery_traffic(eprosima::fastdds::dds::DomainParticipantQos& qos, int domain);

/// Checks on a participant created with apply_security that the plugins are really active:
/// authentication derived its GUID from the certificate's subject (DDS-Security 9.3.3), and access
/// control refuses a writer on a topic no permission grants. Throws SecurityError otherwise.
void verify_participant_security(eprosima::fastdds::dds::DomainParticipant& participant,
                                 eprosima::fastdds::dds::Publisher& publisher,
                                 const SecurityFiles& files);

}  // namespace indisim::dds

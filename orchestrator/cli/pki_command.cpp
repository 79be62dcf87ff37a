// `indisim pki init DIR --hosts H[,H...] [--days N]` and `indisim pki check DIR`: the certificates
// and signed documents DDS-Security needs (docs/security.md), made with the openssl command-line
// tool; and `--secure DIR`, which makes every participant of a process and its children secure.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/dds/security.hpp"
#include "orchestrator/cli/commands.hpp"

extern char** environ;

namespace indisim::cli {
namespace fs = std::filesystem;
namespace {

// Runs `openssl ARGS...`; throws with its error output when it fails.
void openssl(const std::vector<std::string>& args, const fs::path& scratch) {
  std::vector<std::string> command = {"openssl"};
  command.insert(command.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& arg : command) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const fs::path log = scratch / "openssl.log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("cannot run openssl (Debian package openssl): " +
                             std::string(std::strerror(spawned)));
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    throw std::runtime_error("openssl " + args.front() + " failed: " + text.str());
  }
  fs::remove(log);
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string iso_time(std::chrono::system_clock::time_point time) {
  const std::time_t t = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

constexpr char kDomains[] = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

// Every participant must authenticate and be granted; discovery (SEDP), liveliness and every
// topic's data and submessages are encrypted and authenticated with AES-GCM-GMAC. RTPS message
// protection stays off: with every submessage protected it would only encrypt the headers a
// second time.
std::string governance_document() {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
      << "  <domain_access_rules>\n    <domain_rule>\n      " << kDomains << "\n"
      << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      << "      <enable_join_access_control>true</enable_join_access_control>\n"
      << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
      << "      <topic_access_rules>\n        <topic_rule>\n"
      << "          <topic_expression>*</topic_expression>\n"
      << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
      << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
      << "          <enable_read_access_control>true</enable_read_access_control>\n"
      << "          <enable_write_access_control>true</enable_write_access_control>\n"
      << "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
      << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
      << "        </topic_rule>\n      </topic_access_rules>\n"
      << "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return xml.str();
}

void append_criteria(std::ostringstream& xml, const char* kind,
                     const std::vector<std::string_view>& topics) {
  if (topics.empty()) return;
  xml << "        <" << kind << "><topics>";
  for (const auto& topic : topics) xml << "<topic>" << topic << "</topic>";
  // Every partition: sessions are drawn at random, and a node serving any session uses "indisim-*".
  xml << "</topics><partitions><partition>*</partition></partitions></" << kind << ">\n";
}

// One grant per role and host (role_grants), each denying everything else.
std::string permissions_document(const std::vector<std::string>& hosts,
                                 std::chrono::system_clock::time_point not_before,
                                 std::chrono::system_clock::time_point not_after) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n  <permissions>\n";
  for (const auto& host : hosts) {
    for (const auto& grant : dds::role_grants()) {
      xml << "    <grant name=\"" << grant.role << "." << host << "\">\n"
          << "      <subject_name>" << dds::role_subject(grant.role, host) << "</subject_name>\n"
          << "      <validity><not_before>" << iso_time(not_before) << "</not_before><not_after>"
          << iso_time(not_after) << "</not_after></validity>\n"
          << "      <allow_rule>\n        " << kDomains << "\n";
      append_criteria(xml, "publish", grant.publish);
      append_criteria(xml, "subscribe", grant.subscribe);
      xml << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n";
    }
  }
  xml << "  </permissions>\n</dds>\n";
  return xml.str();
}

const std::vector<std::string> kEcKey = {"-newkey", "ec", "-pkeyopt",
                                         "ec_paramgen_curve:prime256v1", "-nodes"};

void make_ca(const fs::path& ca_dir, const std::string& name, const std::string& subject,
             int days) {
  std::vector<std::string> args = {"req", "-x509"};
  args.insert(args.end(), kEcKey.begin(), kEcKey.end());
  args.insert(args.end(), {"-keyout", (ca_dir / (name + ".key")).string(), "-out",
                           (ca_dir / (name + ".pem")).string(), "-days", std::to_string(days),
                           "-subj", subject});
  openssl(args, ca_dir);
}

// RFC 2253 "CN=a,O=b" as the -subj form "/O=b/CN=a".
std::string subj_argument(const std::string& rfc2253) {
  std::string out;
  std::size_t end = rfc2253.size();
  while (true) {
    const std::size_t comma = rfc2253.rfind(',', end - 1);
    const std::size_t begin = comma == std::string::npos ? 0 : comma + 1;
    out += "/" + rfc2253.substr(begin, end - begin);
    if (comma == std::string::npos) break;
    end = comma;
  }
  return out;
}

void make_certificate(const fs::path& dir, const std::string& role, const std::string& subject,
                      const fs::path& ca_dir, int days) {
  const fs::path csr = dir / (role + ".csr");
  std::vector<std::string> args = {"req", "-new"};
  args.insert(args.end(), kEcKey.begin(), kEcKey.end());
  args.insert(args.end(), {"-keyout", (dir / (role + ".key")).string(), "-out", csr.string(),
                           "-subj", subj_argument(subject)});
  openssl(args, dir);
  openssl({"x509", "-req", "-in", csr.string(), "-CA", (ca_dir / "identity_ca.pem").string(),
           "-CAkey", (ca_dir / "identity_ca.key").string(), "-out",
           (dir / (role + ".pem")).string(), "-days", std::to_string(days)},
          dir);
  fs::remove(csr);
}

void sign_document(const fs::path& ca_dir, const fs::path& document, const fs::path& signed_file) {
  openssl({"smime", "-sign", "-text", "-in", document.string(), "-out", signed_file.string(),
           "-signer", (ca_dir / "permissions_ca.pem").string(), "-inkey",
           (ca_dir / "permissions_ca.key").string()},
          ca_dir);
}

std::vector<std::string> split_hosts(const std::string& text) {
  std::vector<std::string> hosts;
  std::stringstream in(text);
  for (std::string host; std::getline(in, host, ',');) {
    const bool valid = !host.empty() && host.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789-_") == std::string::npos;
    if (!valid)
      throw CLI::ValidationError("--hosts", "'" + host + "': a host is letters, digits, - and _");
    hosts.push_back(host);
  }
  return hosts;
}

int pki_init(const fs::path& dir, const std::vector<std::string>& hosts, int days) {
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    std::cerr << "indisim pki init: " << dir.string()
              << " exists and is not empty (it is never overwritten)\n";
    return kExitUsage;
  }
  const fs::path ca_dir = dir / "ca";
  fs::create_directories(ca_dir);
  fs::permissions(ca_dir, fs::perms::owner_all);
  make_ca(ca_dir, "identity_ca", "/O=indisim/CN=indisim identity CA", days);
  make_ca(ca_dir, "permissions_ca", "/O=indisim/CN=indisim permissions CA", days);
  const auto now = std::chrono::system_clock::now();
  write_file(ca_dir / "governance.xml", governance_document());
  write_file(ca_dir / "permissions.xml",
             permissions_document(hosts, now, now + std::chrono::hours(24) * days));
  sign_document(ca_dir, ca_dir / "governance.xml", ca_dir / "governance.p7s");
  sign_document(ca_dir, ca_dir / "permissions.xml", ca_dir / "permissions.p7s");
  for (const auto& host : hosts) {
    const fs::path host_dir = dir / host;
    fs::create_directories(host_dir);
    for (const char* file :
         {"identity_ca.pem", "permissions_ca.pem", "governance.p7s", "permissions.p7s"}) {
      fs::copy_file(ca_dir / file, host_dir / file);
    }
    for (const auto& grant : dds::role_grants()) {
      const std::string role(grant.role);
      make_certificate(host_dir, role, dds::role_subject(role, host), ca_dir, days);
      fs::permissions(host_dir / (role + ".key"), fs::perms::owner_read | fs::perms::owner_write);
    }
    std::printf("%s: certificates of %zu roles, valid %d days (use --secure %s on host %s)\n",
                host_dir.string().c_str(), dds::role_grants().size(), days,
                host_dir.string().c_str(), host.c_str());
  }
  std::printf("%s: the CA keys: keep them off the hosts\n", ca_dir.string().c_str());
  return kExitCompleted;
}

// Each host directory of DIR (or DIR itself when it is one): every role's files verified.
int pki_check(const fs::path& dir) {
  std::vector<fs::path> host_dirs;
  if (fs::exists(dir / "identity_ca.pem")) {
    host_dirs.push_back(dir);
  } else if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      // DIR/ca holds the CA certificates too, but it is no host directory: it has their keys.
      if (entry.is_directory() && fs::exists(entry.path() / "identity_ca.pem") &&
          !fs::exists(entry.path() / "identity_ca.key"))
        host_dirs.push_back(entry.path());
    }
    std::sort(host_dirs.begin(), host_dirs.end());
  }
  if (host_dirs.empty()) {
    std::cerr << "indisim pki check: " << dir.string()
              << ": no security directory (identity_ca.pem) in it\n";
    return kExitUsage;
  }
  int failures = 0;
  for (const auto& host_dir : host_dirs) {
    for (const auto& grant : dds::role_grants()) {
      try {
        const auto identity = dds::verify_security_files(dds::security_files(host_dir, grant.role));
        std::printf("ok  %s/%s: %s, valid until %s\n", host_dir.string().c_str(),
                    std::string(grant.role).c_str(), identity.subject.c_str(),
                    identity.not_after.c_str());
      } catch (const dds::SecurityError& error) {
        std::printf("BAD %s\n", error.what());
        ++failures;
      }
    }
  }
  return failures == 0 ? kExitCompleted : kExitUsage;
}

}  // namespace

void add_security_option(CLI::App& command, std::vector<std::string> roles) {
  command.add_option_function<std::string>(
      "--secure",
      [roles](const std::string& dir) {
        try {
          for (const auto& role : roles) dds::verify_security_files(dds::security_files(dir, role));
        } catch (const dds::SecurityError& error) {
          throw CLI::ValidationError("--secure", error.what());
        }
        setenv(dds::kSecurityDirVariable, fs::absolute(dir).c_str(), 1);
      },
      "DIR: DDS-Security with the certificates and documents in DIR (indisim pki init)");
}

void register_pki_command(CLI::App& app, int& exit_code) {
  CLI::App* pki = app.add_subcommand("pki", "certificates and documents for --secure");
  pki->require_subcommand(1);
  pki->footer("Example: indisim pki init out/pki --hosts lab1,lab2");
  struct Options {
    std::string dir;
    std::string hosts;
    int days = 365;
  };
  auto options = std::make_shared<Options>();
  CLI::App* init = pki->add_subcommand(
      "init",
      "create the identity and permissions CAs, a certificate per role and host, and the "
      "signed governance and permissions documents");
  init->footer("Example: indisim pki init out/pki --hosts lab1,lab2 --days 30");
  init->add_option("dir", options->dir, "new directory: DIR/ca and one DIR/HOST per host")
      ->required();
  init->add_option("--hosts", options->hosts, "H[,H...]: the hosts (names of your choice)")
      ->required();
  init->add_option("--days", options->days, "validity of every certificate, days")
      ->check(CLI::Range(1, 36500));
  init->callback([options, &exit_code] {
    exit_code = pki_init(options->dir, split_hosts(options->hosts), options->days);
  });
  CLI::App* check = pki->add_subcommand(
      "check", "verify a security directory: chains, expiry, signatures, grants");
  check->footer("Example: indisim pki check out/pki/lab1");
  check->add_option("dir", options->dir, "DIR of pki init, or one of its host directories")
      ->required();
  check->callback([options, &exit_code] { exit_code = pki_check(options->dir); });
}

}  // namespace indisim::cli

// What a secure run keeps out (docs/security.md): against a run started with --secure, participants
// of this test program on the same domain try to read its truth frames and to write actuator
// commands into its plant, each with a different flaw in its credentials. None of them may read a
// truth sample or match the plant's command reader, and the run's trace must be byte-identical to
// that of an undisturbed secure run. A capture of the loopback during a secure run must not contain
// the bytes of a sample value. One PKI for the whole executable (one process: ONE_PROCESS), made
// with `indisim pki init` and the openssl tool.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <memory>
#include <thread>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/security.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "indisim_process.hpp"

namespace indisim::test {
namespace {

using namespace eprosima::fastdds::dds;

constexpr int kDomain = 17;  // no other test uses it
const char kHost[] = "local";
// Secure participants authenticate each other pairwise before they match: a run's start-up
// waits a whole second for every handshake request Fast DDS has to resend (docs/security.md), about
// 1 s for the four processes on an idle 2-core machine against 0.13 s without security, and the
// intruders' refused handshakes compete for the same cores. Under `ctest -j2` the default 4 s
// ready timeout leaves too little margin, and start-up time is not what these tests are about.
const char kSecureReadyTimeout[] = "timeouts.ready_s=30";

// Runs `openssl ARGS...` in `dir`; throws with its output when it fails.
void openssl(const fs::path& dir, std::vector<std::string> args) {
  args.insert(args.begin(), "/usr/bin/openssl");
  const pid_t pid = spawn_logged(args, dir / "openssl.out", dir / "openssl.err");
  int status = 0;
  waitpid(pid, &status, 0);
  if (decode_status(status) != 0)
    throw std::runtime_error(args[1] + " failed: " + read_text(dir / "openssl.err"));
}

// A key and certificate for `subject` ("/O=indisim/CN=..."), issued by ca.pem/ca.key of `ca_dir`
// (valid `days`; -1: expired a day ago), into dir/NAME.pem and dir/NAME.key.
void issue(const fs::path& dir, const std::string& name, const std::string& subject,
           const fs::path& ca_pem, const fs::path& ca_key, int days) {
  openssl(dir, {"req", "-new", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
                "-nodes", "-keyout", (dir / (name + ".key")).string(), "-out",
                (dir / (name + ".csr")).string(), "-subj", subject});
  openssl(dir, {"x509", "-req", "-in", (dir / (name + ".csr")).string(), "-CA", ca_pem.string(),
                "-CAkey", ca_key.string(), "-out", (dir / (name + ".pem")).string(), "-days",
                std::to_string(days)});
}

// A permissions document with one grant: `subject` may publish `publish` and subscribe
// `subscribe`, signed by CA ca_pem/ca_key into dir/permissions.p7s.
void sign_permissions(const fs::path& dir, const std::string& subject, const std::string& publish,
                      const std::string& subscribe, const fs::path& ca_pem,
                      const fs::path& ca_key) {
  const std::string domains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";
  auto rule = [](const char* kind, const std::string& topic) {
    return "<" + std::string(kind) + "><topics><topic>" + topic +
           "</topic></topics><partitions><partition>*</partition></partitions></" + kind + ">";
  };
  std::ofstream(dir / "permissions.xml")
      << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<dds><permissions><grant name=\"g\">"
      << "<subject_name>" << subject << "</subject_name><validity><not_before>2000-01-01T00:00:00"
      << "</not_before><not_after>2100-01-01T00:00:00</not_after></validity><allow_rule>" << domains
      << rule("publish", publish) << rule("subscribe", subscribe)
      << "</allow_rule><default>DENY</default></grant></permissions></dds>\n";
  openssl(dir, {"smime", "-sign", "-text", "-in", (dir / "permissions.xml").string(), "-out",
                (dir / "permissions.p7s").string(), "-signer", ca_pem.string(), "-inkey",
                ca_key.string()});
}

std::string session_partition(std::uint32_t session) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "indisim-%08x", session);
  return buffer;
}

// The run id `indisim run` prints first ("run <id> started: ..."), once it is in `stdout_file`.
std::string wait_for_run_id(const fs::path& stdout_file, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = read_text(stdout_file);
    if (text.rfind("run ", 0) == 0 && text.find(' ', 4) != std::string::npos)
      return text.substr(4, text.find(' ', 4) - 4);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

// What an intruder achieved against a run.
struct Intrusion {
  bool participant_created = false;
  int truth_samples_read = 0;
  int truth_writers_matched = 0;    // the plant's truth writer, had it matched
  int command_readers_matched = 0;  // the plant's (and orchestrator's) command readers
  int commands_written = 0;
};

// A participant with `properties` (security settings, possibly flawed) joins the run's partition,
// reads truth_frames and writes actuator_commands with the run's key for `duration_s`.
Intrusion intrude(const std::vector<std::pair<std::string, std::string>>& properties,
                  const dds::RunKey& key, double duration_s) {
  Intrusion out;
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
  for (const auto& [name, value] : properties)
    qos.properties().properties().emplace_back(name, value);
  DomainParticipant* participant = factory->create_participant(kDomain, qos);
  if (participant == nullptr) return out;  // Fast DDS refused its credentials locally
  out.participant_created = true;
  PublisherQos publisher_qos = PUBLISHER_QOS_DEFAULT;
  publisher_qos.partition().push_back(session_partition(key.session).c_str());
  SubscriberQos subscriber_qos = SUBSCRIBER_QOS_DEFAULT;
  subscriber_qos.partition().push_back(session_partition(key.session).c_str());
  Publisher* publisher = participant->create_publisher(publisher_qos);
  Subscriber* subscriber = participant->create_subscriber(subscriber_qos);
  TypeSupport truth_type(new TruthFramesPubSubType());
  TypeSupport command_type(new ActuatorCommandsPubSubType());
  truth_type.register_type(participant);
  command_type.register_type(participant);
  Topic* truth_topic =
      participant->create_topic("truth_frames", truth_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* command_topic = participant->create_topic("actuator_commands",
                                                   command_type.get_type_name(), TOPIC_QOS_DEFAULT);
  // Either may be refused by the intruder's own access control: then it gets nothing either way.
  DataReader* reader = subscriber->create_datareader(truth_topic, DATAREADER_QOS_DEFAULT);
  DataWriter* writer = publisher->create_datawriter(command_topic, DATAWRITER_QOS_DEFAULT);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  ActuatorCommands command;
  command.session(key.session);
  command.controller("controller");
  ActuatorCommand& entry = command.entries().emplace_back();
  entry.run(key.run);
  entry.values({1e6});
  for (int step = 1; std::chrono::steady_clock::now() < deadline; ++step) {
    if (reader != nullptr) {
      TruthFrames sample;
      SampleInfo info;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) ++out.truth_samples_read;
      }
      SubscriptionMatchedStatus matched;
      reader->get_subscription_matched_status(matched);
      out.truth_writers_matched = std::max(out.truth_writers_matched, matched.total_count);
    }
    if (writer != nullptr) {
      entry.step(step);
      entry.t_sample_ns(step * 10'000'000LL);
      if (writer->write(&command)) ++out.commands_written;
      PublicationMatchedStatus matched;
      writer->get_publication_matched_status(matched);
      out.command_readers_matched = std::max(out.command_readers_matched, matched.total_count);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return out;
}

using Properties = std::vector<std::pair<std::string, std::string>>;

// The security properties of Fast DDS's builtin plugins for these files (the names as Fast DDS
// 2.9 documents them, written out here independently of the code under test).
Properties security_properties(const fs::path& identity_ca, const fs::path& certificate,
                               const fs::path& key, const fs::path& permissions_ca,
                               const fs::path& governance, const fs::path& permissions) {
  auto uri = [](const fs::path& file) { return "file://" + file.string(); };
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(identity_ca)},
          {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(certificate)},
          {"dds.sec.auth.builtin.PKI-DH.private_key", uri(key)},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(permissions_ca)},
          {"dds.sec.access.builtin.Access-Permissions.governance", uri(governance)},
          {"dds.sec.access.builtin.Access-Permissions.permissions", uri(permissions)},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

class SecureRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir();
    const Completed init = run_indisim(
        {"pki", "init", (*root_ / "pki").string(), "--hosts", kHost, "--days", "2"}, root_->path());
    ASSERT_EQ(init.exit_code, 0) << init.standard_output << init.standard_error;
    const Completed foreign = run_indisim(
        {"pki", "init", (*root_ / "foreign").string(), "--hosts", kHost}, root_->path());
    ASSERT_EQ(foreign.exit_code, 0) << foreign.standard_error;
    reference_ = new Completed(secure_run(*root_ / "reference"));
    ASSERT_EQ(reference_->exit_code, 0) << reference_->standard_error;
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete root_;
  }

  static fs::path secure_dir() { return *root_ / "pki" / kHost; }
  static fs::path ca_dir() { return *root_ / "pki" / "ca"; }

  // The secure linear demo run of every test, paced so that it lasts `duration_s` of wall time.
  static std::vector<std::string> run_arguments(const fs::path& out) {
    return {"run",      scenario_path("linear_siso"),
            "--out",    out.string(),
            "--mode",   "processes",
            "--set",    "duration_s=2",
            "--set",    kSecureReadyTimeout,
            "--pace",   "1",
            "--domain", std::to_string(kDomain),
            "--secure", secure_dir().string()};
  }
  static Completed secure_run(const fs::path& out) {
    fs::create_directories(out);
    return run_indisim(run_arguments(out), out, 60);
  }

  // Starts a secure run, lets `properties` intrude for two seconds of it, and checks that nothing
  // got through and that the run completed unchanged.
  // `created`: whether Fast DDS creates the intruder's participant at all (it refuses some
  // credentials locally); when it does, the run's participants are what keep it out.
  void expect_kept_out(const std::string& name, const Properties& properties, bool created) {
    const fs::path out = *root_ / name;
    fs::create_directories(out);
    IndisimProcess run(run_arguments(out), out);
    const std::string run_id = wait_for_run_id(out / "stdout.txt", 30);
    const auto key = dds::parse_run_id(run_id);
    ASSERT_TRUE(key.has_value()) << run.standard_output() << run.standard_error();
    const Intrusion intrusion = intrude(properties, *key, 1.5);
    EXPECT_EQ(intrusion.participant_created, created);
    EXPECT_EQ(intrusion.truth_samples_read, 0);
    EXPECT_EQ(intrusion.truth_writers_matched, 0);
    EXPECT_EQ(intrusion.command_readers_matched, 0);
    ASSERT_EQ(run.wait(60), 0) << run.standard_output() << run.standard_error();
    EXPECT_TRUE(read_text(out / "trace.csv") == read_text(*root_ / "reference" / "trace.csv"));
  }

  static TempDir* root_;
  static Completed* reference_;
};

TempDir* SecureRun::root_ = nullptr;
Completed* SecureRun::reference_ = nullptr;

// --secure runs to completion with the same numbers as the run without it, in both modes: security
// changes no sample, only how it travels. In process the 4000 steps of the Citation scenario also
// show that no sample is lost when every participant is in one process (secure samples always cross
// the transport there).
TEST_F(SecureRun, CompletesWithTheTraceOfAPlainRun) {
  const fs::path plain = *root_ / "plain";
  ASSERT_EQ(run_scenario(scenario_path("linear_siso"), plain,
                         {"--mode", "processes", "--set", "duration_s=2"})
                .exit_code,
            0);
  EXPECT_TRUE(read_text(plain / "trace.csv") == read_text(*root_ / "reference" / "trace.csv"));
  const std::vector<std::string> in_process = {"--mode", "inprocess", "--domain",
                                               std::to_string(kDomain)};
  ASSERT_EQ(
      run_scenario(scenario_path("citation_3211"), *root_ / "citation_plain", in_process).exit_code,
      0);
  std::vector<std::string> secure = in_process;
  secure.insert(secure.end(), {"--secure", secure_dir().string(), "--set", kSecureReadyTimeout});
  const Completed run = run_scenario(scenario_path("citation_3211"), *root_ / "citation", secure);
  ASSERT_EQ(run.exit_code, 0) << run.standard_output << run.standard_error;
  EXPECT_TRUE(read_text(*root_ / "citation" / "trace.csv") ==
              read_text(*root_ / "citation_plain" / "trace.csv"));
}

// A participant without any security on the run's domain and partition.
TEST_F(SecureRun, KeepsOutAPlainParticipant) {
  expect_kept_out("plain_intruder", {}, true);
}

// A complete, self-consistent set of credentials from another PKI (its own CAs).
TEST_F(SecureRun, KeepsOutACertificateOfAForeignCa) {
  const fs::path f = *root_ / "foreign" / kHost;
  expect_kept_out(
      "foreign_ca",
      security_properties(f / "identity_ca.pem", f / "controller.pem", f / "controller.key",
                          f / "permissions_ca.pem", f / "governance.p7s", f / "permissions.p7s"),
      true);
}

// An identity the run's identity CA issued, with permissions its permissions CA signed, which
// grant only component_status: neither the truth nor the command topic.
TEST_F(SecureRun, KeepsOutAnIdentityWhosePermissionsDoNotGrantTheTopics) {
  const fs::path dir = *root_ / "ungranted";
  fs::create_directories(dir);
  issue(dir, "intruder", "/O=indisim/CN=intruder.local", ca_dir() / "identity_ca.pem",
        ca_dir() / "identity_ca.key", 2);
  sign_permissions(dir, "CN=intruder.local,O=indisim", "component_status", "component_status",
                   ca_dir() / "permissions_ca.pem", ca_dir() / "permissions_ca.key");
  expect_kept_out("ungranted_run",
                  security_properties(secure_dir() / "identity_ca.pem", dir / "intruder.pem",
                                      dir / "intruder.key", secure_dir() / "permissions_ca.pem",
                                      secure_dir() / "governance.p7s", dir / "permissions.p7s"),
                  true);
}

// The controller's own subject, issued by the run's identity CA and granted by its permissions,
// but expired: Fast DDS does not even create its participant.
TEST_F(SecureRun, KeepsOutAnExpiredCertificate) {
  const fs::path dir = *root_ / "expired";
  fs::create_directories(dir);
  issue(dir, "controller", "/O=indisim/CN=controller.local", ca_dir() / "identity_ca.pem",
        ca_dir() / "identity_ca.key", -1);
  expect_kept_out(
      "expired_run",
      security_properties(secure_dir() / "identity_ca.pem", dir / "controller.pem",
                          dir / "controller.key", secure_dir() / "permissions_ca.pem",
                          secure_dir() / "governance.p7s", secure_dir() / "permissions.p7s"),
      false);
}

// A valid identity whose permissions grant everything it tries, signed by a CA of its own (which
// signs the run's governance again, so the intruder's own participant accepts both).
TEST_F(SecureRun, KeepsOutSelfSignedPermissions) {
  const fs::path dir = *root_ / "self_signed";
  fs::create_directories(dir);
  issue(dir, "intruder", "/O=indisim/CN=intruder.local", ca_dir() / "identity_ca.pem",
        ca_dir() / "identity_ca.key", 2);
  openssl(dir, {"req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
                "-nodes", "-keyout", (dir / "own_ca.key").string(), "-out",
                (dir / "own_ca.pem").string(), "-days", "2", "-subj", "/O=indisim/CN=own CA"});
  sign_permissions(dir, "CN=intruder.local,O=indisim", "actuator_commands", "truth_frames",
                   dir / "own_ca.pem", dir / "own_ca.key");
  openssl(dir, {"smime", "-sign", "-text", "-in", (ca_dir() / "governance.xml").string(), "-out",
                (dir / "governance.p7s").string(), "-signer", (dir / "own_ca.pem").string(),
                "-inkey", (dir / "own_ca.key").string()});
  expect_kept_out("self_signed_run",
                  security_properties(secure_dir() / "identity_ca.pem", dir / "intruder.pem",
                                      dir / "intruder.key", dir / "own_ca.pem",
                                      dir / "governance.p7s", dir / "permissions.p7s"),
                  true);
}

// A valid identity of the run's identity CA whose access control property is misspelled: Fast
// DDS then authenticates it but runs it without access control, so it presents no permissions.
TEST_F(SecureRun, KeepsOutAParticipantWithAMisspelledSecurityProperty) {
  const fs::path dir = *root_ / "misspelled";
  fs::create_directories(dir);
  issue(dir, "intruder", "/O=indisim/CN=intruder.local", ca_dir() / "identity_ca.pem",
        ca_dir() / "identity_ca.key", 2);
  Properties properties =
      security_properties(secure_dir() / "identity_ca.pem", dir / "intruder.pem",
                          dir / "intruder.key", secure_dir() / "permissions_ca.pem",
                          secure_dir() / "governance.p7s", secure_dir() / "permissions.p7s");
  for (auto& [name, value] : properties) {
    if (name == "dds.sec.access.plugin") name = "dds.sec.acces.plugin";
  }
  expect_kept_out("misspelled_run", properties, true);
}

// A batch of two short runs of the linear demo in `dir`.
fs::path write_batch(const fs::path& dir) {
  const fs::path file = dir / "batch.yaml";
  std::ofstream(file) << "base: " << scenario_path("linear_siso") << "\n"
                      << "set: { duration_s: 1, timeouts.ready_s: 30 }\n"
                      << "sweep: { controller.K_x: [5, 7] }\n";
  return file;
}

// A worker started with --secure gives its lanes to a secure batch of its PKI and to no other: the
// same batch without --secure finds no worker within its timeout (exit 1, nothing run), with it
// the batch runs both runs on the worker's lane.
TEST_F(SecureRun, ASecureWorkerServesOnlyASecureBatch) {
  const fs::path dir = *root_ / "worker";
  fs::create_directories(dir / "worker_log");
  const fs::path batch = write_batch(dir);
  IndisimProcess worker(
      {"node", "worker", "--lanes", "1", "--domain", std::to_string(kDomain), "--log-dir",
       (dir / "worker_log").string(), "--secure", secure_dir().string()},
      dir / "worker_log");
  const std::vector<std::string> batch_arguments = {
      "batch",     batch.string(),      "--lanes", "0",        "--workers",
      "1",         "--workers-timeout", "4",       "--domain", std::to_string(kDomain),
      "--no-plots"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> arguments = batch_arguments;
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  };
  fs::create_directories(dir / "plain");
  const Completed plain = run_indisim(with({"--out", (dir / "plain").string()}), dir / "plain", 60);
  EXPECT_EQ(plain.exit_code, 1) << plain.standard_error;
  fs::create_directories(dir / "secure");
  const Completed secure =
      run_indisim(with({"--out", (dir / "secure").string(), "--secure", secure_dir().string()}),
                  dir / "secure", 60);
  EXPECT_EQ(secure.exit_code, 0) << secure.standard_error;
  const std::string results = read_text(dir / "secure" / "results.csv");
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 3) << results;
  kill(worker.pid(), SIGTERM);
  EXPECT_EQ(worker.wait(20), 0);
  EXPECT_EQ(worker.standard_error().find("warning"), std::string::npos);
}

// Without --secure a worker says on stderr that anyone on its domain can use it.
TEST_F(SecureRun, AWorkerWithoutSecureWarnsThatAnyoneCanUseIt) {
  const fs::path dir = *root_ / "plain_worker";
  fs::create_directories(dir);
  IndisimProcess worker({"node", "worker", "--lanes", "1", "--domain", std::to_string(kDomain),
                         "--log-dir", dir.string()},
                        dir);
  bool warned = false;
  for (int i = 0; i < 500 && !warned; ++i) {
    warned = worker.standard_error().find("warning: without --secure, anyone") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(warned) << worker.standard_error();
  kill(worker.pid(), SIGTERM);
  EXPECT_EQ(worker.wait(20), 0);
}

// What the check of indisim's participants (dds::verify_participant_security) says of a
// participant Fast DDS creates with `qos`, checked against the plant's files ("" if it passes).
std::string participant_check_error(const fs::path& security_dir, const DomainParticipantQos& qos) {
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* participant = factory->create_participant(kDomain, qos);
  if (participant == nullptr) return "not created";
  Publisher* publisher = participant->create_publisher(PUBLISHER_QOS_DEFAULT);
  std::string error;
  try {
    dds::verify_participant_security(*participant, *publisher,
                                     dds::security_files(security_dir, "plant"));
  } catch (const dds::SecurityError& refused) {
    error = refused.what();
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return error;
}

// A participant that Fast DDS created without authentication (no or misspelled properties) fails
// the check every indisim participant made with a security directory passes.
TEST_F(SecureRun, TheParticipantCheckRefusesAnUnauthenticatedParticipant) {
  const std::string error = participant_check_error(secure_dir(), PARTICIPANT_QOS_DEFAULT);
  EXPECT_NE(error.find("did not authenticate"), std::string::npos) << error;
}

// The plant's own files with the access control property misspelled: Fast DDS authenticates the
// participant but runs it without access control, and the check says so.
TEST_F(SecureRun, TheParticipantCheckRefusesAParticipantWithoutAccessControl) {
  const fs::path d = secure_dir();
  DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
  for (const auto& [name, value] :
       security_properties(d / "identity_ca.pem", d / "plant.pem", d / "plant.key",
                           d / "permissions_ca.pem", d / "governance.p7s", d / "permissions.p7s")) {
    qos.properties().properties().emplace_back(
        name == "dds.sec.access.plugin" ? "dds.sec.access.plugn" : name, value);
  }
  const std::string error = participant_check_error(d, qos);
  EXPECT_NE(error.find("not under access control"), std::string::npos) << error;
}

// Secure participants created at once in one process, four plants and four sensors, each pair
// authenticating while the others announce themselves: every sensors' truth reader must match
// every plant's truth writer. Each participant discovers the others on two threads at once
// (multicast announcements, and unicast ones with the handshakes), which Fast DDS 2.9.1 does not
// make safe (serialize_discovery_traffic, common/dds/security.cpp): without that lock, 3 of 6
// rounds left a pair unmatched for good. A stuck pair never matches, so the bound (30 s; a round
// took 1.5 to 5 s at load averages of 20 to 25) only decides how long a failure takes to show.
TEST_F(SecureRun, SecureParticipantsCreatedAtOnceAllAuthenticateAndMatch) {
  constexpr int kPerRole = 4;
  setenv(dds::kSecurityDirVariable, secure_dir().c_str(), 1);
  for (int round = 0; round < 3; ++round) {
    std::vector<std::unique_ptr<dds::Participant>> participants(2 * kPerRole);
    std::vector<std::thread> creators;
    for (int i = 0; i < 2 * kPerRole; ++i) {
      creators.emplace_back([&participants, i] {
        dds::ParticipantOptions options;
        options.domain = kDomain;
        options.name = i < kPerRole ? "plant" : "sensors";
        participants[i] = std::make_unique<dds::Participant>(options, "indisim-pairs");
      });
    }
    for (auto& creator : creators) creator.join();
    std::vector<DataWriter*> writers;
    std::vector<DataReader*> readers;
    for (int i = 0; i < 2 * kPerRole; ++i) {
      Topic* topic = participants[i]->topic<TruthFramesPubSubType>();
      if (i < kPerRole)
        writers.push_back(participants[i]->create_writer(topic, "control"));
      else
        readers.push_back(participants[i]->create_reader(topic, "control", nullptr));
    }
    auto unmatched = [&] {
      int missing = 0;
      for (DataWriter* writer : writers) {
        PublicationMatchedStatus status;
        writer->get_publication_matched_status(status);
        missing += kPerRole - status.current_count;
      }
      return missing;
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (unmatched() > 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(unmatched(), 0) << "round " << round;
  }
  unsetenv(dds::kSecurityDirVariable);
}

// The 8 bytes of `value` as CDR (little endian on this host) carries it in a sample.
std::string bytes_of(double value) {
  std::string out(sizeof value, '\0');
  std::memcpy(out.data(), &value, sizeof value);
  return out;
}

// A capture of the loopback interface while a secure run goes on holds the participants'
// announcements, which DDS-Security leaves in clear (so the capture saw the run: it carries the
// plant certificate's subject), but none of the state and command values of the first 20 steps
// that trace.csv shows the run computed: they crossed the loopback encrypted. tcpdump captures the
// UDP ports of the test's domain only (from 7400 + 250 domain, 250 of them: RTPS 2.2 section
// 9.6.1.1), so a plain run of the same scenario elsewhere on the machine, with the same values,
// does not count.
TEST_F(SecureRun, LoopbackCaptureHoldsNoSampleValue) {
  const fs::path dir = *root_ / "capture";
  fs::create_directories(dir);
  const pid_t tcpdump = spawn_logged(
      {"/usr/bin/tcpdump", "-i", "lo", "-U", "-n", "-w", (dir / "lo.pcap").string(), "udp",
       "portrange",
       std::to_string(7400 + 250 * kDomain) + "-" + std::to_string(7649 + 250 * kDomain)},
      dir / "tcpdump.out", dir / "tcpdump.err");
  bool listening = false;
  for (int i = 0; i < 500 && !listening; ++i) {
    listening = read_text(dir / "tcpdump.err").find("listening on") != std::string::npos;
    int status = 0;
    if (!listening && waitpid(tcpdump, &status, WNOHANG) == tcpdump) {
      GTEST_SKIP() << "tcpdump cannot capture on lo (it needs CAP_NET_RAW): "
                   << read_text(dir / "tcpdump.err");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(listening) << read_text(dir / "tcpdump.err");
  const Completed run = secure_run(dir / "run");
  kill(tcpdump, SIGINT);
  waitpid(tcpdump, nullptr, 0);
  ASSERT_EQ(run.exit_code, 0) << run.standard_output << run.standard_error;
  const std::string capture = read_text(dir / "lo.pcap");
  EXPECT_NE(capture.find("CN=plant.local,O=indisim"), std::string::npos);
  const Trace trace = read_trace(dir / "run" / "trace.csv");
  const std::size_t x = trace.column("x");
  const std::size_t u_cmd = trace.column("u_cmd");
  int searched = 0;
  for (std::size_t row = 1; row <= 20 && row < trace.rows.size(); ++row) {
    for (const std::size_t column : {x, u_cmd}) {
      const double value = trace.rows[row][column];
      EXPECT_EQ(capture.find(bytes_of(value)), std::string::npos)
          << "row " << row << " value " << value;
      ++searched;
    }
  }
  EXPECT_EQ(searched, 40);
}

// A copy of the run's security directory with one flaw, given to `indisim run --secure`: it exits 2
// before anything starts, naming the file and the reason, and so does `indisim pki check`.
class FlawedSecurityDir : public SecureRun {
 protected:
  fs::path flawed_copy(const std::string& name) {
    const fs::path dir = *root_ / name;
    fs::copy(secure_dir(), dir);
    return dir;
  }
  void expect_refused(const fs::path& dir, const std::string& file, const std::string& reason) {
    const fs::path out = dir / "out";
    const Completed run =
        run_scenario(scenario_path("linear_siso"), out,
                     {"--domain", std::to_string(kDomain), "--secure", dir.string()});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.standard_error.find((dir / file).string()), std::string::npos)
        << run.standard_error;
    EXPECT_NE(run.standard_error.find(reason), std::string::npos) << run.standard_error;
    EXPECT_FALSE(fs::exists(out / "trace.csv"));
    const Completed check = run_indisim({"pki", "check", dir.string()}, out);
    EXPECT_EQ(check.exit_code, 2);
    EXPECT_NE(check.standard_output.find("BAD " + (dir / file).string()), std::string::npos)
        << check.standard_output;
  }
};

// `indisim pki check` passes the directory `indisim pki init` made.
TEST_F(FlawedSecurityDir, PkiCheckPassesAFreshDirectory) {
  const Completed check = run_indisim({"pki", "check", (*root_ / "pki").string()}, root_->path());
  EXPECT_EQ(check.exit_code, 0) << check.standard_output;
  EXPECT_EQ(check.standard_output.find("BAD"), std::string::npos) << check.standard_output;
}

TEST_F(FlawedSecurityDir, AMissingKeyIsRefused) {
  const fs::path dir = flawed_copy("missing_key");
  fs::remove(dir / "plant.key");
  expect_refused(dir, "plant.key", "missing");
}

TEST_F(FlawedSecurityDir, AnExpiredCertificateIsRefused) {
  const fs::path dir = flawed_copy("expired_certificate");
  issue(dir, "sensors", "/O=indisim/CN=sensors.local", ca_dir() / "identity_ca.pem",
        ca_dir() / "identity_ca.key", -1);
  expect_refused(dir, "sensors.pem", "expired");
}

// One character of the signed governance changed (ENCRYPT -> ENCRYPU): its signature fails.
TEST_F(FlawedSecurityDir, AGovernanceWhoseSignatureDoesNotVerifyIsRefused) {
  const fs::path dir = flawed_copy("tampered_governance");
  std::string text = read_text(dir / "governance.p7s");
  const auto at = text.find("<data_protection_kind>ENCRYPT");
  ASSERT_NE(at, std::string::npos);
  text[at + std::strlen("<data_protection_kind>ENCRYP")] = 'U';
  std::ofstream(dir / "governance.p7s", std::ios::binary | std::ios::trunc) << text;
  expect_refused(dir, "governance.p7s", "signature does not verify");
}

// Permissions signed by a CA other than the directory's permissions CA.
TEST_F(FlawedSecurityDir, PermissionsOfAnotherCaAreRefused) {
  const fs::path dir = flawed_copy("foreign_permissions");
  fs::copy_file(*root_ / "foreign" / kHost / "permissions.p7s", dir / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  expect_refused(dir, "permissions.p7s", "signature does not verify");
}

}  // namespace
}  // namespace indisim::test

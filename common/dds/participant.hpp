// Thin, checked wrappers around Fast DDS 2.9 entities. Every create_* result is checked and throws
// with the entity's name; QoS comes only from the profiles in config/qos.xml (loaded explicitly,
// failing on error, with SKIP_DEFAULT_XML so a stray DEFAULT_FASTRTPS_PROFILES.xml is never picked
// up).
//
// Topic names are the snake_case of the IDL type name (TruthFrames -> truth_frames).
//
// Discovery: multicast by default; where multicast does not reach (no default route, clouds,
// containers) initial peers or a Fast DDS Discovery Server client, chosen by the environment of the
// process (INDISIM_DDS_PEERS, INDISIM_DISCOVERY_SERVER), so child processes inherit it. Security
// (DDS-Security, common/dds/security.hpp) likewise, from INDISIM_SECURITY_DIR.
#pragma once

#include <atomic>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/dds/dispatcher.hpp"
#include "common/dds/local_delivery.hpp"

namespace indisim::dds {

/// Loads the QoS profiles once per process: the file named by INDISIM_QOS_FILE, else the copy of
/// config/qos.xml compiled into the binary. Throws when the XML does not load.
void load_qos_profiles();

/// Registers the type object of every IDL type with Fast DDS (idl/CMakeLists.txt); once per
/// process, before the first topic. Every participant does it.
void register_type_objects();

/// Snake_case topic name of an IDL type name.
std::string topic_name_of(const std::string& type_name);

/// "IP[,IP...]": the hosts whose participants this process contacts directly (unicast), with
/// multicast discovery off.
inline constexpr char kPeersVariable[] = "INDISIM_DDS_PEERS";
/// "IP:PORT": the Fast DDS Discovery Server (`fastdds discovery -i 0 -l IP -p PORT`) this process
/// discovers through, as its client.
inline constexpr char kDiscoveryServerVariable[] = "INDISIM_DISCOVERY_SERVER";
/// Initial peers reach the participants with ids 0 .. kPeerParticipantIds-1 of each peer host (Fast
/// DDS numbers the participants of a host and domain from 0; a worker with L lanes has 3 L + 1).
inline constexpr int kPeerParticipantIds = 32;

/// Seconds: the lease this process's participants announce, how long a peer keeps one it no longer
/// hears before it drops its matches. Unset: the lease of config/qos.xml (3.5 s). `indisim run`,
/// `indisim node orchestrator` and `indisim batch` set it for themselves and their children
/// (set_lease_for) before they create a participant or start a child.
inline constexpr char kLeaseVariable[] = "INDISIM_DDS_LEASE_S";
/// The lease for a heartbeat timeout of `heartbeat_s`: 1 s longer. A peer drops a participant it
/// has not heard for a lease, counted from its last announcement (every 0.5 s, so at least
/// lease - 0.5 s after a cut); the watchdog names the components silent for heartbeat_s, polled
/// every few ms. So a cut shorter than the heartbeat timeout drops no match (reliable delivery
/// repairs what it lost), and a longer one is reported by the watchdog, for every component it
/// cut, before any match is dropped.
double lease_for_heartbeat_timeout(double heartbeat_s);
/// Sets kLeaseVariable to lease_for_heartbeat_timeout(heartbeat_s) for this process and the
/// children it starts from now on.
void set_lease_for(double heartbeat_s);
/// The lease kLeaseVariable gives (nullopt: unset); throws std::invalid_argument naming the
/// variable when it is not a positive number of seconds.
std::optional<double> lease_from_environment();

/// Test only: "P" (a whole percentage, 1 to 100) makes every participant of this process (and of
/// the children it starts) send over Fast DDS's lossy test transport (test_UDPv4Transport), which
/// drops P % of the DATA, DATA_FRAG, HEARTBEAT and ACKNACK messages it sends, with shared memory
/// off: the loss tests of docs/reliability.md. Unset (as always outside those tests): the usual
/// transports.
inline constexpr char kTestLossVariable[] = "INDISIM_TEST_UDP_LOSS_PERCENT";
/// The loss kTestLossVariable gives (nullopt: unset); throws std::invalid_argument naming the
/// variable when it is not a whole number from 1 to 100.
std::optional<int> test_loss_from_environment();

struct Discovery {
  std::vector<std::string> peers;  // IPv4 addresses; empty: no initial peers
  std::string server_address;      // IPv4 address of the discovery server; empty: none
  std::uint16_t server_port = 0;
};

/// Parses "IP[,IP...]" (IPv4); throws std::invalid_argument saying what is wrong.
std::vector<std::string> parse_peers(const std::string& text);
/// Parses "IP:PORT" (IPv4, port 1..65535); throws std::invalid_argument saying what is wrong.
std::pair<std::string, std::uint16_t> parse_discovery_server(const std::string& text);
/// The discovery of this process from kPeersVariable and kDiscoveryServerVariable (at most one of
/// them); throws std::invalid_argument naming the variable when a value is bad.
Discovery discovery_from_environment();

/// Which participant wrote a sample: the GUID prefix of its writer (the first 12 of the GUID's 16
/// bytes), which every endpoint of one participant shares. A node tells its own peers from other
/// writers of the same topic by it (docs/reliability.md, "Forged or stray samples").
using ParticipantId = eprosima::fastrtps::rtps::GuidPrefix_t;

/// "01.0f.4a.2b...": a participant id for messages.
std::string format_participant_id(const ParticipantId& id);

struct ParticipantOptions {
  int domain = 0;
  std::uint32_t session = 0;  // 0: serve any session (partition wildcard)
  /// The participant's role ("plant", "controller:NAME", ...): with a security directory
  /// (common/dds/security.hpp) the certificate and permissions it uses.
  std::string name = "indisim";
  /// Every peer is in this process (inprocess mode): step traffic uses the "step_local" profile,
  /// and goes by local delivery (local_delivery.hpp) while every reader of a writer is here.
  bool local_only = false;
};

class Participant {
 public:
  /// `partition` non-empty: this partition instead of the session's (the batch/worker rendezvous).
  explicit Participant(const ParticipantOptions& options, const std::string& partition = "");
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic for IDL type `PubSubType` (registered on first use).
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic();
  /// The topic of `type`, named after its type name (registered on first use): also for types
  /// built at run time (a DynamicPubSubType from a type object).
  eprosima::fastdds::dds::Topic* topic(eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic,
                                                    const std::string& profile);
  eprosima::fastdds::dds::DataReader* create_reader(
      eprosima::fastdds::dds::Topic* topic, const std::string& profile,
      eprosima::fastdds::dds::DataReaderListener* listener);
  void delete_reader(eprosima::fastdds::dds::DataReader* reader);
  /// The id every sample this participant writes carries.
  ParticipantId id() const;
  /// The channel of local delivery of `topic` for endpoints on `profile`: the step topics of a
  /// local_only participant; nullptr for the others.
  LocalChannel* local_channel(eprosima::fastdds::dds::Topic* topic, const std::string& profile);

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string profile_for(const std::string& profile) const;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  bool local_only_ = false;
  std::string partition_;
};

template <class PubSubType>
eprosima::fastdds::dds::Topic* Participant::topic() {
  return topic(eprosima::fastdds::dds::TypeSupport(new PubSubType()));
}

/// A typed writer; write() throws when Fast DDS refuses the sample (never silently dropped). On a
/// step topic of a local_only participant it hands the sample to the readers in this process
/// directly while they are all the readers it matched (local_delivery.hpp).
template <class Sample>
class Writer {
 public:
  Writer() = default;
  Writer(Participant& participant, eprosima::fastdds::dds::Topic* topic, const std::string& profile)
      : writer_(participant.create_writer(topic, profile)),
        local_(participant.local_channel(topic, profile)),
        id_(participant.id()) {}
  void write(Sample& sample) {
    if (local_ != nullptr) {
      if (local_->deliver(&sample, id_, matched_readers())) return;
      local_ = nullptr;  // a reader elsewhere: through Fast DDS from now on, so the order holds
    }
    if (!writer_->write(&sample)) {
      throw std::runtime_error("DDS write failed on " + writer_->get_topic()->get_name());
    }
  }
  /// Unregisters the instance (key fields of `sample`) of a run that ended, so it holds no writer
  /// memory, as soon as every sample written so far is acknowledged: now, or at a later
  /// forget_acknowledged(). Unregistering earlier breaks Fast DDS 2.9.1 when other instances are
  /// in flight on the same writer (R runs per lane): once the unregistration is acknowledged, the
  /// writer drops all the instance's samples at once (remove_instance_changes, from inside its walk
  /// over the acknowledged samples, StatefulWriter::check_acked_status), and some samples of the
  /// other instances interleaved with them are never removed from its history. Every heartbeat
  /// then sends GAPs for all the holes between them and the newest sample, which each reader
  /// processes one sequence number at a time, so every round of R runs is slower than the one
  /// before until heartbeats are missed. With nothing unacknowledged, the unregistration is the
  /// only sample of its instance left in the history.
  /// The instance is kept as a copy of `sample`, not as its handle: DataWriter::lookup_instance
  /// of Fast DDS 2.9.1 is not implemented (it logs and returns HANDLE_NIL), so a handle looked up
  /// never named an instance, and no instance was ever unregistered.
  /// Not thread-safe, like write(): the caller serialises the calls.
  void forget(const Sample& sample) {
    retired_.push_back(sample);
    forget_acknowledged();
  }
  /// Unregisters the instances forget() holds if every sample written so far is acknowledged
  /// (never waits).
  void forget_acknowledged() {
    if (retired_.empty() || writer_->wait_for_acknowledgments(
                                eprosima::fastrtps::Duration_t(0, 0)) != ReturnCode_t::RETCODE_OK) {
      return;
    }
    for (auto& key : retired_) {
      // Refused for an instance Fast DDS never saw (all its samples went by local delivery).
      if (writer_->unregister_instance(&key, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown) ==
          ReturnCode_t::RETCODE_OK)
        ++unregistered_;
    }
    retired_.clear();
  }
  /// How many instances forget() has unregistered so far.
  std::uint64_t unregistered() const { return unregistered_; }
  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }
  /// The next sample goes by local delivery (every reader it matched so far is in this process).
  bool delivers_locally() const { return local_ != nullptr; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  LocalChannel* local_ = nullptr;  // while it delivers locally
  ParticipantId id_;  // the writer's participant, which its locally delivered samples carry
  std::vector<Sample> retired_;  // the instances of ended runs, still registered
  std::uint64_t unregistered_ = 0;
};

/// Collects the entries a node produces for the runs it advanced together, one sample per session,
/// and writes them at flush(): the runs of a session travel in one sample per hop
/// (docs/ARCHITECTURE.md, "Many runs per message"), so R runs per lane cost about the wake-ups and
/// acknowledgements of one. `Batch` is an IDL type keyed by `session` with a sequence `entries`
/// (TruthFrames, MeasurementFrames, ActuatorCommands). Entries are kept from flush to flush and
/// handed out again, so a lane whose wave keeps its size allocates nothing per step: add() returns
/// an entry that may still hold an earlier step's values, and the caller sets every field. Not
/// thread-safe: the caller serialises the calls (its node's lock).
template <class Batch>
class BatchWriter {
 public:
  using Entry =
      typename std::remove_reference_t<decltype(std::declval<Batch&>().entries())>::value_type;
  /// Every sample starts as `prototype` (its other key fields, e.g. the controller's name).
  BatchWriter(Participant& participant, eprosima::fastdds::dds::Topic* topic,
              const std::string& profile, Batch prototype = {})
      : writer_(participant, topic, profile), prototype_(std::move(prototype)) {}
  /// An entry of the next sample of `session`, to fill completely; valid until the next add() or
  /// flush().
  Entry& add(std::uint32_t session) {
    auto [found, inserted] = pending_.try_emplace(session, Pending{prototype_, 0});
    Pending& pending = found->second;
    if (inserted) pending.sample.session(session);
    auto& entries = pending.sample.entries();
    if (pending.used == entries.size()) entries.emplace_back();
    return entries[pending.used++];
  }
  /// Writes one sample per session with entries; a sample Fast DDS refuses is reported to
  /// `on_failure(session, entry, what)` for each of its entries (never silently dropped).
  template <class OnFailure>
  void flush(OnFailure&& on_failure) {
    for (auto& [session, pending] : pending_) {
      if (pending.used == 0) continue;
      auto& entries = pending.sample.entries();
      entries.resize(pending.used);  // the entries of this step only
      pending.used = 0;
      try {
        writer_.write(pending.sample);
      } catch (const std::exception& error) {
        for (const Entry& entry : entries) on_failure(session, entry, error.what());
      }
    }
  }
  int matched_readers() const { return writer_.matched_readers(); }

 private:
  struct Pending {
    Batch sample;
    std::size_t used = 0;  // entries of sample added since the last flush
  };
  Writer<Batch> writer_;
  Batch prototype_;
  std::map<std::uint32_t, Pending> pending_;  // by session
};

/// A typed reader whose samples are handed to `on_sample` through the dispatcher, and then, once
/// every sample available was taken, `on_drained` (e.g. to flush a BatchWriter). On a step topic of
/// a local_only participant it also takes the samples writers in this process deliver directly
/// (local_delivery.hpp): those first, since a writer delivers locally only before it writes
/// through Fast DDS. `on_sample` takes the sample, or the sample and the ParticipantId of its
/// writer.
template <class Sample>
class Reader final : public eprosima::fastdds::dds::DataReaderListener,
                     public DispatchTarget,
                     public LocalInbox {
 public:
  using Callback = std::function<void(const Sample&, const ParticipantId&)>;
  template <class OnSample>
  Reader(Participant& participant, eprosima::fastdds::dds::Topic* topic, const std::string& profile,
         Dispatcher& dispatcher, OnSample on_sample, std::function<void()> on_drained = {})
      : participant_(participant),
        dispatcher_(dispatcher),
        on_sample_(with_writer(std::move(on_sample))),
        on_drained_(std::move(on_drained)) {
    reader_ = participant.create_reader(topic, profile, this);
    local_ = participant.local_channel(topic, profile);
    if (local_ != nullptr) local_->attach(this);
  }
  ~Reader() override {
    if (local_ != nullptr) local_->detach(this);
    participant_.delete_reader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  // Fast DDS may call this from inside create_reader, before the constructor has stored the
  // reader (a durable sample already waiting, such as a run's CONFIGURE, or a controller joining a
  // running run): the reader is taken from the callback, so process(), posted next, always has it
  // and no announced sample waits for a later one.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    reader_.store(reader, std::memory_order_release);
    dispatcher_.post(this);
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override {
    matched_.store(info.current_count, std::memory_order_relaxed);
  }
  /// A copy of a sample written in this process; the slots are reused, so a steady flow of samples
  /// allocates nothing.
  void deliver(const void* sample, const ParticipantId& writer) override {
    {
      std::lock_guard lock(inbox_mutex_);
      const Sample& copy = *static_cast<const Sample*>(sample);
      if (queued_ == inbox_.size()) {
        inbox_.push_back(copy);
        inbox_writers_.push_back(writer);
      } else {
        inbox_[queued_] = copy;
        inbox_writers_[queued_] = writer;
      }
      ++queued_;
    }
    dispatcher_.post(this);
  }
  void process() override {
    for (;;) {
      std::size_t count = 0;
      {
        std::lock_guard lock(inbox_mutex_);
        std::swap(inbox_, taking_);
        std::swap(inbox_writers_, taking_writers_);
        count = queued_;
        queued_ = 0;
      }
      if (count == 0) break;
      for (std::size_t i = 0; i < count; ++i) on_sample_(taking_[i], taking_writers_[i]);
    }
    eprosima::fastdds::dds::DataReader* reader = reader_.load(std::memory_order_acquire);
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(sample_, info.sample_identity.writer_guid().guidPrefix);
    }
    if (on_drained_) on_drained_();
  }
  /// The writers this reader has matched, as its match callbacks last said: no lock is taken, so a
  /// caller may hold any of its own (the orchestrator reads it under its lock, which a listener of
  /// this reader takes while Fast DDS holds the reader's).
  int matched_writers() const { return matched_.load(std::memory_order_relaxed); }

 private:
  template <class OnSample>
  static Callback with_writer(OnSample on_sample) {
    if constexpr (std::is_invocable_v<OnSample&, const Sample&, const ParticipantId&>) {
      return on_sample;
    } else {
      return [on_sample = std::move(on_sample)](const Sample& sample, const ParticipantId&) {
        on_sample(sample);
      };
    }
  }

  Participant& participant_;
  Dispatcher& dispatcher_;
  Callback on_sample_;
  std::function<void()> on_drained_;
  Sample sample_;
  std::atomic<int> matched_{0};
  std::atomic<eprosima::fastdds::dds::DataReader*> reader_{nullptr};
  LocalChannel* local_ = nullptr;
  std::mutex inbox_mutex_;
  std::vector<Sample> inbox_;                 // samples delivered locally: the first queued_ slots
  std::vector<ParticipantId> inbox_writers_;  // the participant that wrote each
  std::vector<Sample> taking_;                // the slots process() hands out
  std::vector<ParticipantId> taking_writers_;
  std::size_t queued_ = 0;
};

}  // namespace indisim::dds

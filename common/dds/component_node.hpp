// The lifecycle every component node shares (plant, sensors, controller), in the manner of
// ros2_control's components: ComponentNode drives it from run_control and owns everything that is
// the same in all of them; a component (the template argument) implements one transition,
// configuring a run from its facts and its own block, and its step, the handling of its input.
//
// One run (key (session, run)) goes through:
//   RUN_CONFIGURE  Component::configure(key, facts, run) builds the component's state of the run
//                  from the run facts and its own block(s) (common/run_facts.hpp) and returns a
//                  TransitionResult. On success the status is CONFIGURING, then READY once every
//                  endpoint has matched all the run's peers (RunRecord::output_readers,
//                  input_writers): both ends of each path, since a sample written right after a
//                  match can be lost (Fast DDS #2641, #3009); the orchestrator grants the first
//                  step after the last READY. On failure (or an exception) the status is FAILED
//                  with the reason and the run is not kept. A repeated CONFIGURE of a run (control
//                  samples are durable) changes nothing.
//   step           Component::step(key, run, sample, entry) for each entry of the input topic that
//                  belongs to a run the node serves, in arrival order; it sends its output with
//                  emit() (which reports the run's progress), or fail()s the run (FAILED; the
//                  run takes no further input). Component::drained() follows once every input
//                  sample available was handled: it flush()es the output, so that the runs of a
//                  session handled together leave in one sample (docs/ARCHITECTURE.md, "Many
//                  runs per message"). A sample the writer refuses fails the runs it carries.
//   RUN_END        status DONE with the run's lockstep counters; the run's state is released.
//   RUN_SHUTDOWN   a node started for one session stops serving (state() shut_down).
// Writers: the participant whose RUN_CONFIGURE configured a run is its orchestrator; a RUN_END or
// a further input (run_input: the plant's grants) of the run from any other participant fails the
// run ("unexpected writer on <topic>"), since it would end or steer the run for someone else. A
// component checks the writers of its step input itself (the plant: sender() against the
// controllers its grants name).
// A node started for one session (options.session != 0) ignores the control samples of the
// others; a hot-plugged node (options.join_run >= 0) serves that one run of its session and stops
// serving once the run ended (run_ended) or refused its configuration (refused).
//
// Status: published on every change and as a heartbeat every 250 ms (StatusReporter), from a
// thread that takes no lock of the node's, so a long step does not silence it.
//
// Lockstep counters of a run, reported with each of its statuses:
//   frames_in     input entries of the run the component took (the plant: commands integrated);
//   out_of_order  entries of the run for a step the component did not expect (lockstep violation);
//   foreign       step samples (input entries, grants) that reached the node while it served the
//                 run and belong to another session, or to a run of its session it never served.
//                 Entries of a run that already ended here are late, not foreign (its last frames
//                 in flight when RUN_END came), and a hot-plugged node passes over the other runs
//                 of its session without counting them.
//
// Exceptions: one thrown by the component's step (or run_input handler) fails that run with its
// message; one thrown by drained() or after_run_control() fails every run the node serves. None
// leaves a DDS callback.
//
// Threads and locks: every callback of the component runs with the node's lock held. Readers
// deliver through the dispatcher: inline in the listener between processes, in a loop on one
// thread within one process. The endpoints' matched counts are read without the node's lock: Fast
// DDS holds a reader's lock while it calls the listener, which takes the node's lock, so taking
// them in the other order could deadlock.
//
// Test only: options.test_step_sleep_us > 0 makes emit() sleep that long before each output, to
// show that timing changes no number.
//
// A component is a class C built by its node, with
//   static NodeNames names(const NodeOptions&);   its status name and failure label
//   TransitionResult configure(const RunKey&, const RunFacts&, Run&);
//   void step(const RunKey&, Run&, const Input& sample, const <Input entry>& entry);
//   void drained();                  ComponentBase's: flush()
//   void after_run_control();        optional: after run_control samples were handled
//   static Output prototype(const NodeOptions&);  optional: what every output sample starts as
// where Run (deriving from RunRecord) is its state of one run, Input the samples of the step topic
// it steps on and Output those of the one it writes (TruthFrames, MeasurementFrames,
// ActuatorCommands; the node's template arguments name their PubSubTypes). Its constructor
// (from the node) may add inputs (run_input) and the endpoints they need (require_matched). A
// process gets the node from make_node<ComponentNode<C, Run, InputTopic, OutputTopic>>.
#pragma once

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/run_messages.hpp"
#include "common/run_facts.hpp"
#include "idl/RunControlPubSubTypes.h"

namespace indisim::dds {

/// The outcome of a lifecycle transition (ros2_control's CallbackReturn, with the reason).
class TransitionResult {
 public:
  static TransitionResult success() { return TransitionResult(); }
  static TransitionResult failure(std::string reason) {
    TransitionResult result;
    result.failed_ = true;
    result.reason_ = std::move(reason);
    return result;
  }
  bool succeeded() const { return !failed_; }
  /// Why it failed ("" on success).
  const std::string& reason() const { return reason_; }

 private:
  bool failed_ = false;
  std::string reason_;
};

/// What the node keeps of every run; a component's run state derives from it.
struct RunRecord {
  LockstepCounters counters;    // frames_in and out_of_order, kept by the component
  std::int64_t last_step = -1;  // the last step emit() sent (-1: none); DONE reports it
  /// Set on configure when the run's status must carry the block the component runs (a
  /// hot-plugged controller's, which the run records).
  std::string block_yaml;
  bool stopped = false;  // failed, or ended by the component (a crash): takes no further input
  bool ready = false;    // READY was reported
  /// The peers of the run at each end of the node's step paths, set on configure where they are
  /// not these (standby controllers read measurements and write commands too): readers of the
  /// output, and writers of the input.
  int output_readers = 2;
  int input_writers = 1;
  std::int64_t foreign_before = 0;  // the node's foreign count when the run was configured
  /// The participant that configured the run (its orchestrator): the run's further inputs
  /// (run_input) and its RUN_END come from it, and a sample of them from any other writer fails
  /// the run.
  ParticipantId orchestrator;
};

/// Where a node stands in serving (what `indisim node` waits on).
enum class NodeState {
  waiting,  // a hot-plugged node whose run has not configured it yet
  serving,
  shut_down,  // RUN_SHUTDOWN of its session
  run_ended,  // a hot-plugged node's run ended
  refused,    // a hot-plugged node could not configure its run (refusal() says why)
};

/// What the process running a node sees of it.
class Node {
 public:
  virtual ~Node() = default;
  virtual NodeState state() const = 0;
  /// Why a hot-plugged node's run refused it (state() refused).
  virtual std::string refusal() const = 0;
};

/// Makes a node: how a process starts the node of a component.
using NodeFactory = std::unique_ptr<Node>(Participant& participant, Dispatcher& dispatcher,
                                          const NodeOptions& options);

template <class ComponentNodeType>
std::unique_ptr<Node> make_node(Participant& participant, Dispatcher& dispatcher,
                                const NodeOptions& options) {
  return std::make_unique<ComponentNodeType>(participant, dispatcher, options);
}

/// How a node is called: its status name ("plant", "controller:<name>") and the prefix of its
/// failure reasons ("plant", "controller <name>").
struct NodeNames {
  std::string status;
  std::string label;
};

template <class Component, class Run, class InputTopic, class OutputTopic>
class ComponentNode final : public Node {
 public:
  using Input = typename InputTopic::type;
  using Output = typename OutputTopic::type;
  using OutputEntry = typename BatchWriter<Output>::Entry;
  using Runs = std::map<RunKey, std::unique_ptr<Run>>;

  /// Starts serving at once.
  ComponentNode(Participant& participant, Dispatcher& dispatcher, const NodeOptions& options)
      : participant_(participant),
        dispatcher_(dispatcher),
        options_(options),
        label_(Component::names(options).label),
        status_(participant, Component::names(options).status),
        state_(options.join_run >= 0 ? NodeState::waiting : NodeState::serving),
        output_(participant, participant.topic<OutputTopic>(), "step", prototype(options)) {
    static_assert(std::is_base_of_v<RunRecord, Run>,
                  "a component's run state derives from RunRecord");
    component_ = std::make_unique<Component>(*this);
    input_ = std::make_unique<Reader<Input>>(
        participant_, participant_.topic<InputTopic>(), "step", dispatcher_,
        [this](const Input& sample, const ParticipantId& writer) {
          std::lock_guard lock(mutex_);
          sender_ = writer;
          for (const auto& entry : sample.entries()) {
            const RunKey key{sample.session(), entry.run()};
            if (Run* run = served(key))
              guarded(key, *run, [&] { component_->step(key, *run, sample, entry); });
          }
        },
        [this] {
          std::lock_guard lock(mutex_);
          guarded_all([&] { component_->drained(); });
        });
    std::function<void()> after_control;
    if constexpr (requires(Component & c) { c.after_run_control(); }) {
      after_control = [this] {
        std::lock_guard lock(mutex_);
        guarded_all([&] { component_->after_run_control(); });
      };
    }
    control_reader_ = std::make_unique<Reader<RunControl>>(
        participant_, participant_.topic<RunControlPubSubType>(), "control", dispatcher_,
        [this](const RunControl& control, const ParticipantId& writer) {
          on_control(control, writer);
        },
        std::move(after_control));
    status_.start_ticking([this] { check_readiness(); });
  }
  /// Stops taking samples before anything they deliver into goes.
  ~ComponentNode() override {
    status_.stop_ticking();
    control_reader_.reset();
    input_.reset();
    component_.reset();
  }
  ComponentNode(const ComponentNode&) = delete;
  ComponentNode& operator=(const ComponentNode&) = delete;

  NodeState state() const override { return state_.load(std::memory_order_acquire); }
  std::string refusal() const override {
    std::lock_guard lock(mutex_);
    return refusal_;
  }

  // For the component (its constructor, or its callbacks with the node's lock held).

  /// One more endpoint that must have matched `required` peers before a run is READY (e.g. a
  /// component's second input: `matched` counts its writers). Only from the component's
  /// constructor.
  void require_matched(std::function<int()> matched, int required) {
    endpoints_.push_back({std::move(matched), required});
  }
  /// A further input keyed by run (StepGrant: the topic of `Topic`) on the "step" profile, written
  /// by the run's orchestrator: `on_sample(key, run, sample)` for each sample of a run this node
  /// serves, then `on_drained()`, both with the node's lock held. A sample of a served run from
  /// another participant fails the run ("unexpected writer on <topic>").
  template <class Topic, class OnSample, class OnDrained>
  std::unique_ptr<Reader<typename Topic::type>> run_input(OnSample on_sample,
                                                          OnDrained on_drained) {
    using Sample = typename Topic::type;
    return std::make_unique<Reader<Sample>>(
        participant_, participant_.topic<Topic>(), "step", dispatcher_,
        [this, on_sample, topic = topic_name_of(Topic().getName())](const Sample& sample,
                                                                    const ParticipantId& writer) {
          std::lock_guard lock(mutex_);
          const RunKey key = key_of(sample);
          Run* run = served(key);
          if (run == nullptr) return;
          if (writer != run->orchestrator) {
            fail_unexpected_writer(key, *run, topic, writer);
            return;
          }
          guarded(key, *run, [&] { on_sample(key, *run, sample); });
        },
        [this, on_drained] {
          std::lock_guard lock(mutex_);
          guarded_all(on_drained);
        });
  }
  /// The participant that wrote the input sample being handled (valid in step()).
  const ParticipantId& sender() const { return sender_; }
  /// Every run this node serves, by (session, run): a session's runs are one range.
  Runs& runs() { return runs_; }
  const NodeOptions& options() const { return options_; }
  /// The output entry of `run` (key `key`) for `step` at t_ns, its other fields to be set by the
  /// caller, valid until the next emit() or flush(); also reports the progress (the heartbeat
  /// carries it). The test-only sleep comes first.
  OutputEntry& emit(const RunKey& key, Run& run, std::int64_t step, std::int64_t t_ns) {
    sleep_for_test();
    OutputEntry& entry = output_.add(key.session);
    entry.run(key.run);
    entry.step(step);
    entry.t_sample_ns(t_ns);
    run.last_step = step;
    status_.progress(key, step, t_ns, counters_of(run));
    return entry;
  }
  /// Fails `run` at `step`: FAILED with "<label>: <reason>"; it takes no further input.
  void fail(const RunKey& key, Run& run, std::int64_t step, std::int64_t t_ns,
            const std::string& reason) {
    run.stopped = true;
    status_.update(key, COMPONENT_FAILED, step, t_ns, counters_of(run), label_ + ": " + reason);
  }
  /// Writes what emit() collected, one sample per session; a sample Fast DDS refuses fails every
  /// run it carries.
  void flush() {
    output_.flush([this](std::uint32_t session, const OutputEntry& entry, const char* what) {
      const RunKey key{session, entry.run()};
      auto found = runs_.find(key);
      if (found != runs_.end()) fail(key, *found->second, entry.step(), entry.t_sample_ns(), what);
    });
  }

 private:
  void fail_unexpected_writer(const RunKey& key, Run& run, const std::string& topic,
                              const ParticipantId& writer) {
    fail(key, run, run.last_step, 0,
         "unexpected writer on " + topic + ": participant " + format_participant_id(writer) +
             " is not the run's orchestrator " + format_participant_id(run.orchestrator));
  }

  /// Test only: the sleep before each output (NodeOptions::test_step_sleep_us).
  void sleep_for_test() const {
    if (options_.test_step_sleep_us > 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(options_.test_step_sleep_us));
    }
  }

  /// Runs library code of the component for `run`: an exception fails the run with its message
  /// (FAILED, so the orchestrator ends it) instead of leaving the DDS callback, where it would
  /// abort the process.
  template <class Work>
  void guarded(const RunKey& key, Run& run, Work&& work) {
    try {
      work();
    } catch (const std::exception& error) {
      spdlog::error("run {}: {} failed: {}", key.run, label_, error.what());
      fail(key, run, run.last_step, 0, error.what());
    }
  }
  /// The same for work that concerns every run the node serves (drained(), after_run_control()):
  /// an exception fails each run still taking input.
  template <class Work>
  void guarded_all(Work&& work) {
    try {
      work();
    } catch (const std::exception& error) {
      spdlog::error("{} failed: {}", label_, error.what());
      for (auto& [key, run] : runs_) {
        if (!run->stopped) fail(key, *run, run->last_step, 0, error.what());
      }
    }
  }

  struct Endpoint {
    std::function<int()> matched;
    int required = 1;
  };

  static Output prototype(const NodeOptions& options) {
    if constexpr (requires { Component::prototype(options); }) {
      return Component::prototype(options);
    } else {
      return Output();
    }
  }
  bool joined() const { return options_.join_run >= 0; }
  bool joined_to(const RunKey& key) const {
    return joined() && key.run == static_cast<std::uint32_t>(options_.join_run);
  }

  /// The run `key` when this node serves it and it takes input; else counts what is foreign.
  Run* served(const RunKey& key) {
    if (options_.session != 0 && key.session != options_.session) {
      ++foreign_;
      return nullptr;
    }
    if (joined() && !joined_to(key)) return nullptr;
    auto found = runs_.find(key);
    if (found == runs_.end()) {
      if (!ended_.contains(key)) ++foreign_;
      return nullptr;
    }
    return found->second->stopped ? nullptr : found->second.get();
  }

  LockstepCounters counters_of(const Run& run) const {
    LockstepCounters counters = run.counters;
    counters.foreign = foreign_ - run.foreign_before;
    return counters;
  }

  void set_state(NodeState state) { state_.store(state, std::memory_order_release); }

  void on_control(const RunControl& control, const ParticipantId& writer) {
    const RunKey key = key_of(control);
    if (options_.session != 0 && key.session != options_.session) return;
    if (control.command() == RUN_SHUTDOWN) {
      // Only nodes started for one invocation exit with it; shared nodes serve the next.
      if (options_.session != 0) set_state(NodeState::shut_down);
      return;
    }
    if (joined() && !joined_to(key)) return;
    std::unique_lock lock(mutex_);
    if (control.command() == RUN_END) {
      end(key, writer);
      return;
    }
    if (runs_.count(key) || ended_.contains(key)) return;
    configure(key, control, writer);
    lock.unlock();
    check_readiness();
  }

  void configure(const RunKey& key, const RunControl& control, const ParticipantId& writer) {
    auto run = std::make_unique<Run>();
    run->orchestrator = writer;
    TransitionResult result = TransitionResult::success();
    try {
      result = component_->configure(key, facts_of(control), *run);
    } catch (const std::exception& error) {
      result = TransitionResult::failure(error.what());
    }
    if (!result.succeeded()) {
      spdlog::error("run {}: cannot configure {}: {}", key.run, label_, result.reason());
      status_.update(key, COMPONENT_FAILED, -1, 0, {}, label_ + ": " + result.reason());
      ended_.add(key);
      if (joined()) {
        refusal_ = result.reason();
        set_state(NodeState::refused);
      }
      return;
    }
    run->foreign_before = foreign_;
    if (!run->block_yaml.empty()) status_.describe(key, run->block_yaml);
    status_.update(key, COMPONENT_CONFIGURING, -1, 0, counters_of(*run));
    runs_[key] = std::move(run);
    if (joined()) set_state(NodeState::serving);
  }

  void end(const RunKey& key, const ParticipantId& writer) {
    auto found = runs_.find(key);
    if (found == runs_.end()) return;
    if (writer != found->second->orchestrator) {
      if (!found->second->stopped)
        fail_unexpected_writer(key, *found->second, "run_control", writer);
      return;
    }
    status_.update(key, COMPONENT_DONE, found->second->last_step, 0, counters_of(*found->second));
    runs_.erase(found);
    ended_.add(key);
    if (joined()) set_state(NodeState::run_ended);
  }

  void check_readiness() {
    // Without the node's lock (see the top of this file).
    for (const auto& endpoint : endpoints_) {
      if (endpoint.matched() < endpoint.required) return;
    }
    const int output_readers = output_.matched_readers();
    const int input_writers = input_->matched_writers();
    std::lock_guard lock(mutex_);
    for (auto& [key, run] : runs_) {
      if (run->ready || output_readers < run->output_readers ||
          input_writers < run->input_writers) {
        continue;
      }
      run->ready = true;
      status_.update(key, COMPONENT_READY, -1, 0, counters_of(*run));
    }
  }

  Participant& participant_;
  Dispatcher& dispatcher_;
  NodeOptions options_;
  std::string label_;
  StatusReporter status_;
  mutable std::mutex mutex_;
  Runs runs_;
  EndedRuns ended_;
  std::int64_t foreign_ = 0;  // foreign step samples since the node started
  ParticipantId sender_;      // the writer of the input sample being handled
  std::string refusal_;
  std::atomic<NodeState> state_;
  std::vector<Endpoint> endpoints_;
  BatchWriter<Output> output_;
  // Last: they deliver into everything above.
  std::unique_ptr<Component> component_;
  std::unique_ptr<Reader<Input>> input_;
  std::unique_ptr<Reader<RunControl>> control_reader_;
};

/// What every component starts from: the node it belongs to, and drained() flushing the output.
template <class NodeType>
class ComponentBase {
 public:
  using Node = NodeType;
  explicit ComponentBase(NodeType& node) : node_(node) {}
  void drained() { node_.flush(); }

 protected:
  NodeType& node_;
};

}  // namespace indisim::dds

// `indisim echo TOPIC [--run RUN]`: prints the samples of a topic of a running co-simulation as
// YAML documents, fields named as in the IDL (docs/reference/cli.md). The samples are decoded from
// the type objects every participant registers (idl/CMakeLists.txt), not from the generated
// classes, so every topic is printed by the same code. The step topics are read BEST_EFFORT
// (profile "observe"): the run's writers never wait for this reader.
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <yaml-cpp/yaml.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "orchestrator/batch/worker_protocol.hpp"
#include "orchestrator/cli/commands.hpp"

namespace indisim::cli {
namespace {

namespace types = eprosima::fastrtps::types;

struct TopicInfo {
  std::string type;      // IDL type name
  std::string profile;   // the reader's QoS profile
  bool workers = false;  // in the batch/worker partition, not a session's
};

// The topics of docs/ARCHITECTURE.md "Topics" and the batch/worker rendezvous.
const std::map<std::string, TopicInfo>& topics() {
  static const std::map<std::string, TopicInfo> table = {
      {"actuator_commands", {"ActuatorCommands", "observe"}},
      {"component_status", {"ComponentStatus", "status"}},
      {"lane_order", {"LaneOrder", "control"}},
      {"lane_request", {"LaneRequest", "status", true}},
      {"lane_result", {"LaneResult", "control"}},
      {"lane_state", {"LaneState", "status", true}},
      {"measurement_frames", {"MeasurementFrames", "observe"}},
      {"run_control", {"RunControl", "control"}},
      {"run_summary", {"RunSummary", "control"}},
      {"step_grant", {"StepGrant", "observe"}},
      {"swap_decision", {"SwapDecision", "control"}},
      {"swap_request", {"SwapRequest", "control"}},
      {"truth_frames", {"TruthFrames", "observe"}},
      {"worker_offer", {"WorkerOffer", "status", true}},
  };
  return table;
}

std::string topic_list() {
  std::string out;
  for (const auto& [name, info] : topics()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

YAML::Node struct_to_yaml(types::DynamicData* data, const types::DynamicType_ptr& type);

/// Member `id` of `data` (a struct's member, or a sequence's element at that index) of `type`.
YAML::Node value_to_yaml(types::DynamicData* data, types::MemberId id,
                         const types::DynamicType_ptr& type) {
  switch (type->get_kind()) {
    case types::TK_BOOLEAN:
      return YAML::Node(data->get_bool_value(id));
    case types::TK_BYTE:
      return YAML::Node(static_cast<unsigned>(data->get_byte_value(id)));
    case types::TK_INT32:
      return YAML::Node(data->get_int32_value(id));
    case types::TK_UINT32:
      return YAML::Node(data->get_uint32_value(id));
    case types::TK_INT64:
      return YAML::Node(data->get_int64_value(id));
    case types::TK_UINT64:
      return YAML::Node(data->get_uint64_value(id));
    case types::TK_FLOAT64:
      return YAML::Node(data->get_float64_value(id));
    case types::TK_STRING8:
      return YAML::Node(data->get_string_value(id));
    case types::TK_ENUM:
      return YAML::Node(data->get_enum_value(id));
    case types::TK_STRUCTURE: {
      types::DynamicData* member = data->loan_value(id);
      YAML::Node node = struct_to_yaml(member, type);
      data->return_loaned_value(member);
      return node;
    }
    case types::TK_SEQUENCE: {
      types::DynamicData* sequence = data->loan_value(id);
      const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      YAML::Node node(YAML::NodeType::Sequence);
      for (std::uint32_t i = 0; i < sequence->get_item_count(); ++i)
        node.push_back(value_to_yaml(sequence, i, element));
      data->return_loaned_value(sequence);
      // Numbers on one line; a sequence of structs one entry per block.
      if (element->get_kind() != types::TK_STRUCTURE) node.SetStyle(YAML::EmitterStyle::Flow);
      return node;
    }
    default:
      throw std::logic_error("indisim echo: IDL type kind " + std::to_string(type->get_kind()) +
                             " is not printed");
  }
}

YAML::Node struct_to_yaml(types::DynamicData* data, const types::DynamicType_ptr& type) {
  std::map<types::MemberId, types::DynamicTypeMember*> members;  // IDL order
  type->get_all_members(members);
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [id, member] : members) {
    node[member->get_name()] = value_to_yaml(data, id, member->get_descriptor()->get_type());
  }
  return node;
}

/// The sample as it concerns run `run`: a sample of another run is dropped (nullopt), a frame
/// sample keeps the entries of `run` only.
std::optional<YAML::Node> of_run(YAML::Node sample, std::uint32_t run) {
  if (sample["run"] && sample["run"].as<std::uint32_t>() != run) return std::nullopt;
  if (sample["entries"]) {
    YAML::Node kept(YAML::NodeType::Sequence);
    for (const auto& entry : sample["entries"]) {
      if (entry["run"].as<std::uint32_t>() == run) kept.push_back(entry);
    }
    if (kept.size() == 0) return std::nullopt;
    sample["entries"] = kept;
  }
  return sample;
}

/// The dynamic type of IDL type `name`, from its registered type object.
types::DynamicType_ptr dynamic_type(const std::string& name) {
  auto* factory = types::TypeObjectFactory::get_instance();
  const types::TypeIdentifier* identifier = factory->get_type_identifier(name, true);
  const types::TypeObject* object = factory->get_type_object(name, true);
  types::DynamicType_ptr type;
  if (identifier != nullptr && object != nullptr)
    type = factory->build_dynamic_type(name, identifier, object);
  if (!type) throw std::runtime_error("indisim echo: no type object for IDL type " + name);
  return type;
}

struct EchoOptions {
  std::string topic;
  std::string run;
  long count = 0;  // 0: until interrupted
  double timeout_s = 0;
  int domain = 0;
};

int echo(const EchoOptions& options) {
  const TopicInfo& info = topics().at(options.topic);
  std::optional<dds::RunKey> key;
  if (!options.run.empty()) key = dds::parse_run_id(options.run);
  dds::register_type_objects();
  const types::DynamicType_ptr type = dynamic_type(info.type);
  // Matched by type name: the type object of a type built at run time is not byte for byte the
  // generated one, which Fast DDS would then refuse to match.
  auto* pubsub = new types::DynamicPubSubType(type);
  pubsub->auto_fill_type_object(false);
  eprosima::fastdds::dds::TypeSupport support(pubsub);
  dds::Participant participant({options.domain, key ? key->session : 0, "echo"},
                               info.workers ? batch::kWorkerPartition : "");
  eprosima::fastdds::dds::DataReader* reader =
      participant.create_reader(participant.topic(support), info.profile, nullptr);
  types::DynamicData_ptr data(types::DynamicDataFactory::get_instance()->create_data(type));

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.timeout_s);
  long printed = 0;
  while (interrupt_signal.load() == 0 && (options.count == 0 || printed < options.count) &&
         (options.timeout_s <= 0 || Clock::now() < deadline)) {
    if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000))) continue;
    eprosima::fastdds::dds::SampleInfo sample_info;
    while ((options.count == 0 || printed < options.count) &&
           reader->take_next_sample(data.get(), &sample_info) == ReturnCode_t::RETCODE_OK) {
      if (!sample_info.valid_data) continue;
      std::optional<YAML::Node> sample = struct_to_yaml(data.get(), type);
      if (key) sample = of_run(*sample, key->run);
      if (!sample) continue;
      YAML::Emitter out;
      out << *sample;
      std::printf("---\n%s\n", out.c_str());
      std::fflush(stdout);
      ++printed;
    }
  }
  participant.delete_reader(reader);
  if (interrupt_signal.load() != 0) return kExitInterrupted;
  if (options.count > 0 && printed < options.count) {
    std::fprintf(stderr, "indisim echo: %ld of %ld samples of %s within %g s\n", printed,
                 options.count, options.topic.c_str(), options.timeout_s);
    return kExitFailed;
  }
  return kExitCompleted;
}

}  // namespace

void register_echo_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EchoOptions>();
  CLI::App* command =
      app.add_subcommand("echo", "print the samples of a topic of a running co-simulation as YAML");
  command->footer("Example: indisim echo truth_frames --run 3fa9c2d1-0 --count 3");
  command->add_option("topic", options->topic, "topic name: " + topic_list())
      ->required()
      ->check([](const std::string& name) {
        return topics().count(name) ? std::string() : "unknown topic; topics: " + topic_list();
      });
  command
      ->add_option("--run", options->run,
                   "only this run (the id `indisim run` prints); default: every run on the domain")
      ->check([](const std::string& text) {
        return dds::parse_run_id(text) ? std::string() : "not a run id like 3fa9c2d1-0";
      });
  command->add_option("--count", options->count, "exit after N samples (0: until Ctrl-C)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--timeout", options->timeout_s, "exit after S seconds (0: no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--domain", options->domain, "DDS domain")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  add_discovery_options(*command);
  add_security_option(*command, {"echo"});
  command->callback([options, &exit_code] {
    if (!options->run.empty() && topics().at(options->topic).workers) {
      throw CLI::ValidationError("--run", options->topic + " belongs to no run");
    }
    install_interrupt_handlers();
    exit_code = echo(*options);
  });
}

}  // namespace indisim::cli

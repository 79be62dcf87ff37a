#include "command_path/command_path_params.hpp"

#include <set>
#include <string>

#include "common/names.hpp"

namespace indisim::command_path {
namespace {

// The warning or --set error for keys of actuators this model does not have names them "not used
// by" this.
constexpr const char* kOtherVehicle = "this vehicle's model (it has no such signal)";

CommandChannelParams load_channel(const config::ParamReader& reader, const std::string& actuator) {
  CommandChannelParams channel;
  channel.delay = reader.duration(
      "delay_s", "transport delay of the " + actuator + " command from controller to actuator, s",
      0, {.min = 0});
  const config::SampleClock clock = reader.sample_clock("the " + actuator + " sample-and-hold");
  channel.sample_time = clock.sample_time;
  channel.phase = clock.phase;
  return channel;
}

}  // namespace

std::vector<CommandChannelParams> load_command_path_params(const config::ParamReader& sensors_block,
                                                           const SignalLayout& actuators,
                                                           const SignalVocabulary& vocabulary) {
  std::vector<CommandChannelParams> channels(actuators.size());
  const config::ParamReader command = sensors_block.child("cmd");
  std::set<std::string> other_vehicle_keys;
  for (const auto& name : command.keys()) {
    if (const auto index = actuators.find(name)) {
      channels[*index] = load_channel(command.child(name), name);
    } else if (vocabulary(name)) {
      const auto keys = command.leaf_keys(name);
      other_vehicle_keys.insert(keys.begin(), keys.end());
    } else {
      command.fail(name, "unknown actuator (not in the signal vocabulary)" +
                             suggestion(name, actuators.names()));
    }
  }
  if (!other_vehicle_keys.empty()) {
    command.context().tolerate(command.path(), other_vehicle_keys, kOtherVehicle);
  }
  // `indisim keys` lists every actuator's keys, also those left at their defaults.
  if (command.context().catalog != nullptr) {
    for (const auto& actuator : actuators) {
      if (!command.has(actuator.name))
        (void)load_channel(command.child(actuator.name), actuator.name);
    }
  }
  return channels;
}

}  // namespace indisim::command_path

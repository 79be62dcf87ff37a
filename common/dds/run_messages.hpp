// Translation between the plain run types of common/ and the IDL samples that carry them: the run
// facts in RunControl (RUN_CONFIGURE), the controller schedule in RunFacts and StepGrant, and the
// participants of the run's controllers in StepGrant.
#pragma once

#include <map>
#include <string>

#include "common/dds/node_support.hpp"
#include "common/run_facts.hpp"
#include "common/swap_schedule.hpp"
#include "idl/RunControl.h"
#include "idl/StepGrant.h"

namespace indisim::dds {

/// The RUN_CONFIGURE sample of run `key` with its facts.
RunControl configure_sample(const RunKey& key, const indisim::RunFacts& facts);
/// The facts a RUN_CONFIGURE sample carries.
indisim::RunFacts facts_of(const RunControl& control);

/// The schedule as the IDL sequence of StepGrant and RunFacts.
std::vector<::ScheduledSwap> to_samples(const SwapSchedule& schedule);
SwapSchedule schedule_of(const std::vector<::ScheduledSwap>& swaps);

/// The participant each controller of a run writes its commands from, by controller name
/// ("controller" or NAME).
using ControllerWriters = std::map<std::string, ParticipantId>;
std::vector<::ControllerWriter> to_samples(const ControllerWriters& writers);
ControllerWriters controller_writers_of(const std::vector<::ControllerWriter>& writers);

}  // namespace indisim::dds

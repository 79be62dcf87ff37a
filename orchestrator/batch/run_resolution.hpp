// The scenario of one run of a batch, resolved exactly as `indisim run` resolves it: by the batch
// when it validates its runs and starts one on a process lane, and by an in-process lane process
// (`indisim node lane`) for the runs it is given, so that both hold the same scenario.
#pragma once

#include <cstddef>
#include <memory>

#include "orchestrator/batch/batch_spec.hpp"
#include "scenario/scenario.hpp"

namespace indisim::batch {

/// The scenario of run `point` (its overrides applied, its seed recorded in the text); a
/// configuration error names the run and, where the key is one the batch varies, its value.
/// Throws config::ConfigError.
std::shared_ptr<scenario::Scenario> resolve_named(const BatchSpec& spec, const RunPoint& point);

/// The hash a run's resolved text is validated by (resolve_validated).
std::size_t scenario_text_hash(const scenario::Scenario& s);

/// The scenario of run `point` as validated (its text hashing to `text_hash`); throws
/// config::ConfigError when the files it is resolved from changed since, rather than running
/// something else than was validated.
std::shared_ptr<scenario::Scenario> resolve_validated(const BatchSpec& spec, const RunPoint& point,
                                                      std::size_t text_hash);

}  // namespace indisim::batch

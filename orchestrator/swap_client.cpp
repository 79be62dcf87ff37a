#include "orchestrator/swap_client.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>

#include "common/dds/participant.hpp"
#include "idl/SwapDecisionPubSubTypes.h"
#include "idl/SwapRequestPubSubTypes.h"

namespace indisim::orchestrator {

std::optional<SwapAnswer> request_swap(const dds::RunKey& run, const std::string& controller,
                                       Nanoseconds at, int domain, double timeout_s) {
  dds::Dispatcher dispatcher(dds::Dispatcher::Mode::inline_in_listener);
  dds::Participant participant({domain, run.session, "swap"});
  std::mutex mutex;
  std::condition_variable answered;
  std::optional<SwapDecision> decision;
  std::random_device device;  // identifies the request only
  const std::uint64_t request_id = (static_cast<std::uint64_t>(device()) << 32) | device();
  dds::Reader<SwapDecision> reader(participant, participant.topic<SwapDecisionPubSubType>(),
                                   "control", dispatcher, [&](const SwapDecision& sample) {
                                     if (sample.request_id() != request_id) return;
                                     std::lock_guard lock(mutex);
                                     decision = sample;
                                     answered.notify_all();
                                   });
  dds::Writer<SwapRequest> writer(participant, participant.topic<SwapRequestPubSubType>(),
                                  "control");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while ((writer.matched_readers() < 1 || reader.matched_writers() < 1) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  SwapRequest request;
  request.session(run.session);
  request.run(run.run);
  request.request_id(request_id);
  request.controller(controller);
  request.step(-1);
  request.t_sample_ns(at);
  writer.write(request);
  std::unique_lock lock(mutex);
  answered.wait_until(lock, deadline, [&] { return decision.has_value(); });
  if (!decision) return std::nullopt;
  return SwapAnswer{decision->accepted(), decision->step(), decision->t_sample_ns(),
                    decision->reason()};
}

}  // namespace indisim::orchestrator

#include "components/sim_clock/lockstep_barrier.h"

namespace flisp::sim_clock {

LockstepBarrier::LockstepBarrier(std::vector<std::string> processes) {
  for (auto& process : processes) acks_[process] = Ack{};
}

void LockstepBarrier::acknowledge(const std::string& process, uint64_t step, uint64_t samples_sent,
                                  uint64_t samples_received) {
  auto it = acks_.find(process);
  if (it == acks_.end() || (it->second.seen && step < it->second.step)) return;
  it->second = Ack{true, step, samples_sent, samples_received};
}

// More receipts than sends is nothing to wait for: a reader that matched after a
// sample was written can still get it from the writer's history, counted as a
// receipt without a send of this run's accounting. Waiting for exactly zero
// stalled lock-step runs (every tick forced after ack_timeout_s, "in flight"
// -1, -2, ... in sim_lockstep_determinism_test), so only samples still owed
// (in_flight() > 0) hold the tick back.
bool LockstepBarrier::complete(uint64_t step) const {
  return missing(step).empty() && in_flight() <= 0;
}

std::vector<std::string> LockstepBarrier::missing(uint64_t step) const {
  std::vector<std::string> result;
  for (const auto& [process, ack] : acks_) {
    if (!ack.seen || ack.step < step) result.push_back(process);
  }
  return result;
}

int64_t LockstepBarrier::in_flight() const {
  return static_cast<int64_t>(samples_sent()) - static_cast<int64_t>(samples_received());
}

uint64_t LockstepBarrier::samples_sent() const {
  uint64_t sum = 0;
  for (const auto& [process, ack] : acks_) sum += ack.sent;
  return sum;
}

uint64_t LockstepBarrier::samples_received() const {
  uint64_t sum = 0;
  for (const auto& [process, ack] : acks_) sum += ack.received;
  return sum;
}

}  // namespace flisp::sim_clock

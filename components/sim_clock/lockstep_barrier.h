// When may the next lock-step tick go out? When every expected process has
// acknowledged the current step and every sample sent between processes has
// been received (the sums of their counters agree). Plain logic, no threads.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flisp::sim_clock {

class LockstepBarrier {
 public:
  explicit LockstepBarrier(std::vector<std::string> processes);

  /// Records a process's acknowledgement (the latest per process counts).
  /// Acks from processes not expected are ignored.
  void acknowledge(const std::string& process, uint64_t step, uint64_t samples_sent,
                   uint64_t samples_received);
  /// True when all processes acknowledged `step` and no sample is owed
  /// (in_flight() <= 0; more receipts than sends are history deliveries).
  /// complete(0): every process has announced itself (ready for the first tick).
  bool complete(uint64_t step) const;
  /// Processes that have not acknowledged `step` yet, for timeout messages.
  std::vector<std::string> missing(uint64_t step) const;
  /// Samples sent between processes but not yet received.
  int64_t in_flight() const;
  /// The sums over the latest acknowledgements.
  uint64_t samples_sent() const;
  uint64_t samples_received() const;

 private:
  struct Ack {
    bool seen = false;
    uint64_t step = 0;
    uint64_t sent = 0;
    uint64_t received = 0;
  };
  std::map<std::string, Ack> acks_;
};

}  // namespace flisp::sim_clock

// When a vehicle's trajectory follower held (setpoints with hold set): the
// time spent holding, the episodes and the first few of them with their reason.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flisp::mission {

struct HoldEpisode {
  double start_s = 0.0;
  double duration_s = 0.0;  ///< up to the last setpoint seen, while it lasts
  std::string reason;       ///< of the episode's first setpoint
};

class HoldRecord {
 public:
  /// Keeps the first `listed` episodes in full.
  explicit HoldRecord(std::size_t listed) : listed_(listed) {}

  /// A setpoint at t [s]. Each interval between setpoints counts to the state
  /// of the setpoint that began it.
  void add(double t_s, bool hold, const std::string& reason);

  bool holding() const { return holding_; }
  const std::string& reason() const { return reason_; }
  double hold_time_s() const { return hold_time_s_; }
  std::size_t episodes() const { return episodes_; }
  const std::vector<HoldEpisode>& first_episodes() const { return first_; }

 private:
  std::size_t listed_;
  bool any_ = false;
  bool holding_ = false;
  double last_t_s_ = 0.0;
  std::string reason_;
  double hold_time_s_ = 0.0;
  std::size_t episodes_ = 0;
  std::vector<HoldEpisode> first_;
};

}  // namespace flisp::mission

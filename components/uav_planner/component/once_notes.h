// What uav/flisp_planner says once rather than every cycle: a count that comes
// with each frame is noted when it first appears and again only when it changes
// materially; a condition (where P_h came from) is noted when it changes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace flisp::uav {

/// Decides when a per-frame count is worth saying: when it becomes non-zero, when
/// it returns to zero, and when it has left [half, double] of the last said value.
class CountNote {
 public:
  bool worth_saying(std::size_t count) {
    const bool say = !said_ ? count > 0
                            : (count == 0) != (*said_ == 0) || 2 * count < *said_ || count > 2 * *said_;
    if (say) said_ = count;
    return say;
  }

 private:
  std::optional<std::size_t> said_;
};

/// Decides when a condition, named by `key`, is worth saying: when it differs
/// from the last one said.
class ChangeNote {
 public:
  bool worth_saying(const std::string& key) {
    if (said_ && *said_ == key) return false;
    said_ = key;
    return true;
  }

 private:
  std::optional<std::string> said_;
};

}  // namespace flisp::uav

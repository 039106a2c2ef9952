// What uav/flisp_planner says once rather than every cycle (the status of each
// cycle carries the details): a kind of condition the first time it occurs
// (clouds with points without a return, which an organized scan always has in
// varying numbers; the lintel memory's odometry missing or stale), and a
// condition (where P_h came from) when it changes.
#pragma once

#include <optional>
#include <set>
#include <string>

namespace flisp::uav {

/// Decides when a kind of condition, named by `kind`, is worth saying: the
/// first time it occurs, never again.
class FirstNote {
 public:
  bool worth_saying(const std::string& kind) { return said_.insert(kind).second; }

 private:
  std::set<std::string> said_;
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

// StampedHistory: messages kept in stamp order, sampled strictly before a time.
#include <catch2/catch.hpp>

#include <memory>

#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"

namespace {

using flisp::core::StampedHistory;
using flisp::msg::PoseStamped;

std::shared_ptr<const PoseStamped> pose_at(int64_t ns, double x) {
  auto pose = std::make_shared<PoseStamped>();
  pose->header().stamp(flisp::core::to_msg_time(ns));
  pose->pose().position().x(x);
  return pose;
}

}  // namespace

TEST_CASE("latest_before ignores a message stamped at the sampling time itself") {
  StampedHistory<PoseStamped> history;
  CHECK(history.latest_before(100) == nullptr);
  history.add(pose_at(10, 1.0));
  history.add(pose_at(20, 2.0));
  CHECK(history.latest_before(20)->pose().position().x() == 1.0);
  CHECK(history.latest_before(21)->pose().position().x() == 2.0);
  CHECK(history.latest_before(10) == nullptr);
}

TEST_CASE("late arrivals are placed by stamp and the oldest are dropped when full") {
  StampedHistory<PoseStamped> history(3);
  history.add(pose_at(30, 3.0));
  history.add(pose_at(10, 1.0));
  history.add(pose_at(20, 2.0));
  CHECK(history.latest_before(25)->pose().position().x() == 2.0);
  history.add(pose_at(40, 4.0));
  CHECK(history.size() == 3);
  CHECK(history.latest_before(15) == nullptr);  // stamp 10 was the oldest
  CHECK(history.latest_before(100)->pose().position().x() == 4.0);
}

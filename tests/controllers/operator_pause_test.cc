// The operator's pause of the UGV follower (components/controllers/operator_pause.h):
// which commands apply and their age limit (the braking is ugv_stop_ramp_test.cc's).
#include <catch2/catch.hpp>

#include <cmath>

#include "components/controllers/operator_pause.h"

using flisp::control::OperatorOrderKind;
using flisp::control::OperatorPause;
using flisp::control::OperatorPauseParams;

TEST_CASE("pause and resume apply to this vehicle or to every receiver, fresh ones only") {
  OperatorPause pause(OperatorPauseParams{"ugv", 5.0});
  CHECK_FALSE(pause.paused());
  // Another vehicle's, and commands that are no pause or resume, change nothing.
  CHECK(pause.apply("uav", OperatorOrderKind::kPause, "monitor:alice", "", 0.1).empty());
  CHECK(pause.apply("", OperatorOrderKind::kOther, "monitor:alice", "", 0.1).empty());
  CHECK_FALSE(pause.paused());
  // Too old (or stamped too far ahead): ignored, and said so.
  CHECK(pause.apply("", OperatorOrderKind::kPause, "monitor:alice", "", 7.25) ==
        "ignored the operator's pause from monitor:alice (7.2 s old, limit 5.0 s)");
  CHECK(!pause.apply("", OperatorOrderKind::kPause, "monitor:alice", "", -6.0).empty());
  CHECK_FALSE(pause.paused());

  CHECK(pause.apply("", OperatorOrderKind::kPause, "monitor:alice", "a person ahead", 0.2) ==
        "paused by monitor:alice: a person ahead");
  CHECK(pause.paused());
  CHECK(pause.reason() == "operator pause (monitor:alice): a person ahead");
  CHECK(pause.apply("ugv", OperatorOrderKind::kPause, "monitor:bob", "", 0.2).empty());  // already paused
  CHECK(pause.reason() == "operator pause (monitor:alice): a person ahead");
  CHECK(pause.apply("ugv", OperatorOrderKind::kResume, "monitor:bob", "", 0.0) == "resumed by monitor:bob");
  CHECK_FALSE(pause.paused());
  CHECK(pause.reason().empty());
}

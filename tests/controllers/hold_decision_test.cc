#include <catch2/catch.hpp>

#include "components/controllers/hold_decision.h"

namespace flisp::control {
namespace {

TEST_CASE("a hold's kind leaves out the age that grows each tick", "[hold]") {
  const HoldLimits limits{1.0, 0.5};
  const std::string older = hold_reason({0.2, "", 0.55, true, ""}, limits);
  const std::string oldest = hold_reason({0.2, "", 0.65, true, ""}, limits);
  CHECK(older != oldest);
  CHECK(hold_kind(older) == hold_kind(oldest));
  CHECK(hold_kind(older) != hold_kind(hold_reason({3.0, "", 0.05, true, ""}, limits)));
  CHECK(hold_kind("path: BLOCKED: person ahead") == "path: BLOCKED: person ahead");
  CHECK(hold_kind("").empty());
}

TEST_CASE("followers hold without a fresh state, a fresh usable path and a trajectory", "[hold]") {
  const HoldLimits limits{1.0, 0.5};
  FollowerInputs ok{0.2, "", 0.05, true, ""};
  CHECK(hold_reason(ok, limits).empty());

  FollowerInputs no_state = ok;
  no_state.state_age_s.reset();
  CHECK(hold_reason(no_state, limits) == "no vehicle state received");
  FollowerInputs stale_state = ok;
  stale_state.state_age_s = 0.6;
  CHECK_THAT(hold_reason(stale_state, limits), Catch::StartsWith("vehicle state stale"));
  FollowerInputs unplaced_state = ok;
  unplaced_state.state_problem = "no UGV odometry near uav_pose's stamp";
  CHECK(hold_reason(unplaced_state, limits) == "vehicle state: no UGV odometry near uav_pose's stamp");
  FollowerInputs no_path = ok;
  no_path.path_age_s.reset();
  CHECK(hold_reason(no_path, limits) == "no path received");
  FollowerInputs blocked = ok;
  blocked.path_problem = "BLOCKED: person ahead";
  CHECK(hold_reason(blocked, limits) == "path: BLOCKED: person ahead");
  FollowerInputs stale_path = ok;
  stale_path.path_age_s = 1.5;
  CHECK_THAT(hold_reason(stale_path, limits), Catch::StartsWith("path stale"));
  FollowerInputs done = ok;
  done.have_trajectory = false;
  CHECK_THAT(hold_reason(done, limits), Catch::StartsWith("no trajectory"));
}

}  // namespace
}  // namespace flisp::control

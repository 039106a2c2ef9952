// The track's states: searching until confirmed, coasting without fixes,
// lost after the coasting limit (or a too uncertain prediction), and
// reacquired after a loss only once confirmed again.
#include <catch2/catch.hpp>

#include "components/gimbal_tracker/search_pattern.h"
#include "components/gimbal_tracker/track_state_machine.h"

namespace flisp::tracker {
namespace {

TEST_CASE("searching becomes tracking after confirm_fixes fixes in a row", "[gimbal_tracker]") {
  TrackStateMachine m{TrackStateParams{}};
  CHECK(m.state() == TrackState::kSearching);
  CHECK_FALSE(m.publishing());
  m.fix(0.0, true);
  m.fix(1.0, true);  // too late after the first: the count restarts
  m.fix(1.1, true);
  CHECK(m.state() == TrackState::kSearching);
  m.fix(1.2, true);
  CHECK(m.state() == TrackState::kTracking);
  CHECK(m.publishing());
  CHECK(m.reason().empty());
}

TEST_CASE("no fixes: coasting, then lost at the coasting limit, with a reason", "[gimbal_tracker]") {
  TrackStateParams p;
  p.coast_after_s = 0.3;
  p.max_coast_s = 3.0;
  TrackStateMachine m{p};
  for (double t : {0.0, 0.1, 0.2}) m.fix(t, true);
  m.update(0.4, 0.1);
  CHECK(m.state() == TrackState::kTracking);
  m.update(0.6, 0.2);
  CHECK(m.state() == TrackState::kCoasting);
  CHECK(m.publishing());
  m.fix(0.7, true);  // one fix ends coasting
  CHECK(m.state() == TrackState::kTracking);
  m.update(3.6, 1.0);
  CHECK(m.state() == TrackState::kCoasting);
  m.update(3.8, 1.0);
  CHECK(m.state() == TrackState::kLost);
  CHECK_FALSE(m.publishing());
  CHECK_THAT(m.reason(), Catch::Contains("no camera or LiDAR fix for 3.1"));
  CHECK(m.time_since_fix(3.8) == Approx(3.1));
  m.fix(5.0, true);
  CHECK(m.state() == TrackState::kLost);  // one fix does not reacquire
  m.fix(5.1, true);
  m.fix(5.2, true);
  CHECK(m.state() == TrackState::kTracking);
}

TEST_CASE("LiDAR fixes alone do not hold a track beyond the coasting limit", "[gimbal_tracker]") {
  TrackStateMachine m{TrackStateParams{}};
  for (double t : {0.0, 0.1, 0.2}) m.fix(t, true);
  for (double t = 0.3; t < 3.15; t += 0.1) {
    m.fix(t, false);
    m.update(t, 0.1);
  }
  CHECK(m.state() == TrackState::kTracking);
  m.fix(3.3, false);
  m.update(3.3, 0.1);
  CHECK(m.state() == TrackState::kLost);
  CHECK_THAT(m.reason(), Catch::Contains("no camera fix for 3.1") && Catch::Contains("LiDAR alone"));
}

TEST_CASE("a prediction too uncertain is lost before the coasting limit", "[gimbal_tracker]") {
  TrackStateMachine m{TrackStateParams{}};
  for (double t : {0.0, 0.1, 0.2}) m.fix(t, true);
  m.update(1.0, 3.5);
  CHECK(m.state() == TrackState::kLost);
  CHECK_THAT(m.reason(), Catch::Contains("std. dev."));
}

TEST_CASE("the search sweeps pan either side of its centre", "[gimbal_tracker]") {
  SearchParams p;
  p.amplitude_rad = 0.6;
  p.rate_radps = 0.3;
  const PointingAngles centre{0.2, 0.3};
  CHECK(search_pointing(p, centre, 0.0).angles.pan_rad == Approx(0.2));
  CHECK(search_pointing(p, centre, 2.0).angles.pan_rad == Approx(0.8));
  CHECK(search_pointing(p, centre, 3.0).pan_rate == Approx(-0.3));
  CHECK(search_pointing(p, centre, 6.0).angles.pan_rad == Approx(-0.4));
  CHECK(search_pointing(p, centre, 8.0).angles.pan_rad == Approx(0.2).margin(1e-9));
  CHECK(search_pointing(p, centre, 5.0).angles.tilt_rad == Approx(0.3));
}

}  // namespace
}  // namespace flisp::tracker

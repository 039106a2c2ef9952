// Progress along a path measured horizontally (components/controllers/
// path_progress.h): projections on straight and bent polylines, heights and
// vertical legs ignored, points before the start and past the end.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "components/controllers/path_progress.h"

namespace flisp::control {
namespace {

// 10 m along x, a 90 degree left turn, 10 m along y; climbing 3 -> 5 m.
PathProgress bent() {
  return PathProgress({{0, 0, 3}, {5, 0, 3.5}, {10, 0, 4}, {10, 5, 4.5}, {10, 10, 5}});
}

TEST_CASE("progress on a straight path ignores the lateral and vertical offset", "[path_progress]") {
  const PathProgress path({{0, 0, 5}, {1, 0, 5}, {2, 0, 5}, {3, 0, 5}});
  REQUIRE(path.usable());
  CHECK(path.length_m() == Approx(3.0));
  CHECK(path.arc_length_of({1.25, 0.0, 5.0}) == Approx(1.25));
  CHECK(path.arc_length_of({1.25, 0.8, 0.0}) == Approx(1.25));   // the UGV, below and beside it
  CHECK(path.arc_length_of({2.5, -1.5, 9.0}) == Approx(2.5));
}

TEST_CASE("progress on a bent path follows the bend", "[path_progress]") {
  const PathProgress path = bent();
  CHECK(path.length_m() == Approx(20.0));
  CHECK(path.arc_length_of({7.0, 0.3, 0.0}) == Approx(7.0));
  CHECK(path.arc_length_of({9.7, 4.0, 0.0}) == Approx(14.0));   // on the second leg
  CHECK(path.arc_length_of({11.0, 8.0, 9.0}) == Approx(18.0));
  // Off the corner, outside the bend: the corner itself.
  CHECK(path.arc_length_of({11.0, -1.0, 0.0}) == Approx(10.0));
  // Inside the bend, nearer the second leg than the first.
  CHECK(path.arc_length_of({9.0, 2.0, 0.0}) == Approx(12.0));
}

TEST_CASE("progress extends past the path's start and end", "[path_progress]") {
  const PathProgress path = bent();
  CHECK(path.arc_length_of({-1.5, 0.2, 0.0}) == Approx(-1.5));  // behind the start: negative
  CHECK(path.arc_length_of({10.1, 12.0, 0.0}) == Approx(22.0)); // past the end
  const PathProgress straight({{0, 0, 0}, {2, 0, 0}});
  CHECK(straight.arc_length_of({-3.0, 1.0, 0.0}) == Approx(-3.0));
  CHECK(straight.arc_length_of({5.0, -1.0, 0.0}) == Approx(5.0));
}

TEST_CASE("vertical legs add no progress; a path without horizontal extent measures none",
          "[path_progress]") {
  // A dive at x = 4: the path's length is its horizontal length.
  const PathProgress dive({{0, 0, 5}, {4, 0, 5}, {4, 0, 3}, {8, 0, 3}});
  REQUIRE(dive.usable());
  CHECK(dive.length_m() == Approx(8.0));
  CHECK(dive.arc_length_of({6.0, 0.0, 0.0}) == Approx(6.0));
  const PathProgress climb({{1, 1, 3}, {1, 1, 5}});
  CHECK_FALSE(climb.usable());
  CHECK(climb.arc_length_of({3.0, 1.0, 0.0}) == 0.0);
  CHECK_FALSE(PathProgress({}).usable());
}

TEST_CASE("the heading at an arc length is its segment's, the end segments beyond the ends",
          "[path_progress]") {
  const PathProgress path = bent();
  CHECK(path.heading_at(3.0) == Approx(0.0).margin(1e-12));
  CHECK(path.heading_at(12.0) == Approx(M_PI / 2));
  CHECK(path.heading_at(-4.0) == Approx(0.0).margin(1e-12));  // before the start
  CHECK(path.heading_at(25.0) == Approx(M_PI / 2));           // past the end
  // A dive's vertical leg has no horizontal extent: the legs around it count.
  const PathProgress dive({{0, 0, 5}, {4, 0, 5}, {4, 0, 3}, {4, 4, 3}});
  CHECK(dive.heading_at(6.0) == Approx(M_PI / 2));
  CHECK(PathProgress({{1, 1, 3}, {1, 1, 5}}).heading_at(0.0) == 0.0);
}

}  // namespace
}  // namespace flisp::control

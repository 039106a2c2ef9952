// uav/flisp_planner's centreline matching (component/centreline_wait.h): a UGV
// path gets the centreline of its stamp whether it comes before or after it; an
// unconnected input never delays a path; a lost centreline is let go of at the
// next path or centreline, and a stopped stream delays three paths at most.
#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "components/uav_planner/component/centreline_wait.h"
#include "core/clock.h"

namespace flisp::uav::test {
namespace {

constexpr core::TimeNs kTolerance = 1000;  // 1 us

std::shared_ptr<const msg::Path> centreline_at(core::TimeNs stamp) {
  auto path = std::make_shared<msg::Path>();
  path->header().stamp(core::to_msg_time(stamp));
  return path;
}

struct Handed {
  int path;
  core::TimeNs centreline_stamp;  // -1: none
  CentrelineMiss miss;
};

struct Recorder {
  std::vector<Handed> handed;
  CentrelineWait<int> wait{kTolerance, 4,
                           [this](const int& path, const std::shared_ptr<const msg::Path>& c,
                                  CentrelineMiss miss) {
                             handed.push_back({path, c ? core::stamp_of(*c) : -1, miss});
                           }};
};

const core::TimeNs kFrame = 100'000'000;  // 10 Hz

TEST_CASE("centreline wait: never connected, every path at once without", "[uav_planner]") {
  Recorder r;
  for (int k = 0; k < 3; ++k) r.wait.add_path(k * kFrame, k);
  REQUIRE(r.handed.size() == 3);
  for (const Handed& h : r.handed) {
    CHECK(h.centreline_stamp == -1);
    CHECK(h.miss == CentrelineMiss::not_seen);
  }
  CHECK(!r.wait.waiting());
}

TEST_CASE("centreline wait: the centreline after its path, or before it", "[uav_planner]") {
  Recorder r;
  r.wait.add_path(0, 0);                  // nothing seen yet: at once, without
  r.wait.add_centreline(centreline_at(0));  // its centreline, too late: kept
  r.wait.add_path(kFrame, 1);             // centrelines come now: it waits ...
  CHECK(r.wait.waiting());
  r.wait.add_centreline(centreline_at(kFrame + 300));  // ... within the tolerance
  r.wait.add_centreline(centreline_at(2 * kFrame));    // before its path
  r.wait.add_path(2 * kFrame, 2);
  REQUIRE(r.handed.size() == 3);
  CHECK(r.handed[0].miss == CentrelineMiss::not_seen);
  CHECK(r.handed[1].path == 1);
  CHECK(r.handed[1].centreline_stamp == kFrame + 300);
  CHECK(r.handed[1].miss == CentrelineMiss::none);
  CHECK(r.handed[2].path == 2);
  CHECK(r.handed[2].centreline_stamp == 2 * kFrame);
}

TEST_CASE("centreline wait: a lost centreline is let go of, then paths wait again",
          "[uav_planner]") {
  Recorder r;
  r.wait.add_centreline(centreline_at(0));
  r.wait.add_path(0, 0);
  r.wait.add_path(kFrame, 1);  // its centreline is lost ...
  CHECK(r.wait.waiting());
  r.wait.add_centreline(centreline_at(2 * kFrame));  // ... a later one shows it
  REQUIRE(r.handed.size() == 2);
  CHECK(r.handed[1].path == 1);
  CHECK(r.handed[1].miss == CentrelineMiss::lost);
  r.wait.add_path(2 * kFrame, 2);  // found at once
  // The stream stops: each path waits until the next, three in a row; then at once.
  for (int k = 3; k <= 6; ++k) r.wait.add_path(k * kFrame, k);
  REQUIRE(r.handed.size() == 7);
  CHECK(r.handed[2].centreline_stamp == 2 * kFrame);
  for (int k = 3; k <= 5; ++k) {
    CHECK(r.handed[k].path == k);
    CHECK(r.handed[k].miss == CentrelineMiss::lost);
  }
  CHECK(r.handed[6].path == 6);
  CHECK(r.handed[6].miss == CentrelineMiss::not_seen);
  CHECK(!r.wait.waiting());
  r.wait.add_path(7 * kFrame, 7);
  REQUIRE(r.handed.size() == 8);
  CHECK(r.handed[7].miss == CentrelineMiss::not_seen);
  // A centreline comes again: paths wait again, and a neighbouring frame's
  // centreline never matches (1 us, not 100 ms).
  r.wait.add_centreline(centreline_at(8 * kFrame + 2000));
  r.wait.add_path(8 * kFrame, 8);
  CHECK(r.wait.waiting());
}

}  // namespace
}  // namespace flisp::uav::test

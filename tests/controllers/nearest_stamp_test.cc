// nearest_before: the UAV follower composes a pose relative to the UGV with
// the UGV odometry stamped nearest it, among the samples it may use now.
#include <catch2/catch.hpp>

#include <memory>

#include "components/controllers/component/nearest_stamp.h"
#include "flisp/msg/geometry.h"

namespace flisp::control {
namespace {

core::StampedHistory<msg::Odometry> every_20_ms(int count) {
  core::StampedHistory<msg::Odometry> history(64);
  for (int i = 0; i < count; ++i) {
    auto o = std::make_shared<msg::Odometry>();
    o->header().stamp(core::to_msg_time(i * 20'000'000LL));
    history.add(o);
  }
  return history;
}

core::TimeNs ms(double v) { return static_cast<core::TimeNs>(v * 1e6); }
core::TimeNs stamp_or_minus_one(const core::StampedHistory<msg::Odometry>::Ptr& m) {
  return m ? core::stamp_of(*m) : -1;
}

TEST_CASE("nearest_before picks the nearest stamp on either side", "[nearest_stamp]") {
  const auto history = every_20_ms(10);  // 0, 20, ..., 180 ms
  CHECK(stamp_or_minus_one(nearest_before(history, ms(47), ms(1000))) == ms(40));
  CHECK(stamp_or_minus_one(nearest_before(history, ms(53), ms(1000))) == ms(60));
  CHECK(stamp_or_minus_one(nearest_before(history, ms(60), ms(1000))) == ms(60));
  CHECK(stamp_or_minus_one(nearest_before(history, ms(50), ms(1000))) == ms(60));  // a tie: the later
  CHECK(stamp_or_minus_one(nearest_before(history, ms(500), ms(1000))) == ms(180));
  CHECK(stamp_or_minus_one(nearest_before(history, ms(-30), ms(1000))) == 0);
}

TEST_CASE("nearest_before never uses a sample stamped at or after `before`", "[nearest_stamp]") {
  const auto history = every_20_ms(10);
  CHECK(stamp_or_minus_one(nearest_before(history, ms(100), ms(100))) == ms(80));
  CHECK(stamp_or_minus_one(nearest_before(history, ms(100), ms(0))) == -1);
}

}  // namespace
}  // namespace flisp::control

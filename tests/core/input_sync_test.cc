// Approximate-time pairing and latest-of-each, as plain logic.
#include <catch2/catch.hpp>

#include <vector>

#include "core/input_sync.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/imu.h"

using flisp::core::LatestOfEach;
using flisp::core::NearestStampSync;
using flisp::msg::Imu;
using flisp::msg::PoseStamped;

namespace {
constexpr flisp::core::TimeNs kMs = 1000000;

template <class T>
std::shared_ptr<const T> stamped(flisp::core::TimeNs ns, uint32_t seq = 0) {
  auto message = std::make_shared<T>();
  message->header().stamp(flisp::core::to_msg_time(ns));
  message->header().seq(seq);
  return message;
}

struct Pairs {
  std::vector<std::pair<uint32_t, uint32_t>> seqs;  // (primary seq, secondary seq)
  auto handler() {
    return [this](const std::shared_ptr<const PoseStamped>& p, const std::shared_ptr<const Imu>& s) {
      seqs.emplace_back(p->header().seq(), s->header().seq());
    };
  }
};
}  // namespace

TEST_CASE("each primary gets the secondary nearest in stamp once it is bracketed") {
  Pairs pairs;
  NearestStampSync<PoseStamped, Imu> sync(5 * kMs, 100, 4, pairs.handler());
  for (uint32_t i = 0; i < 10; ++i) sync.add_secondary(stamped<Imu>(i * 10 * kMs, i));  // 0..90 ms
  sync.add_primary(stamped<PoseStamped>(42 * kMs, 1));  // nearest: 40 ms (seq 4)
  sync.add_primary(stamped<PoseStamped>(57 * kMs, 2));  // nearest: 60 ms (seq 6)
  REQUIRE(pairs.seqs.size() == 2);
  CHECK(pairs.seqs[0] == std::make_pair(1u, 4u));
  CHECK(pairs.seqs[1] == std::make_pair(2u, 6u));
}

TEST_CASE("a primary newer than every secondary waits for a later one") {
  Pairs pairs;
  NearestStampSync<PoseStamped, Imu> sync(20 * kMs, 100, 4, pairs.handler());
  sync.add_secondary(stamped<Imu>(100 * kMs, 1));
  sync.add_primary(stamped<PoseStamped>(108 * kMs, 7));
  CHECK(pairs.seqs.empty());  // 110 ms might still come and be nearer
  CHECK(sync.pending() == 1);
  sync.add_secondary(stamped<Imu>(110 * kMs, 2));
  REQUIRE(pairs.seqs.size() == 1);
  CHECK(pairs.seqs[0] == std::make_pair(7u, 2u));
}

TEST_CASE("primaries with no secondary within tolerance are dropped and counted") {
  Pairs pairs;
  NearestStampSync<PoseStamped, Imu> sync(5 * kMs, 100, 4, pairs.handler());
  sync.add_secondary(stamped<Imu>(0, 1));
  sync.add_secondary(stamped<Imu>(100 * kMs, 2));
  sync.add_primary(stamped<PoseStamped>(50 * kMs, 3));
  CHECK(pairs.seqs.empty());
  CHECK(sync.unmatched() == 1);
}

TEST_CASE("too many waiting primaries are resolved with what has arrived") {
  Pairs pairs;
  NearestStampSync<PoseStamped, Imu> sync(50 * kMs, 100, 2, pairs.handler());
  sync.add_secondary(stamped<Imu>(0, 1));
  for (uint32_t i = 1; i <= 3; ++i) sync.add_primary(stamped<PoseStamped>(i * 10 * kMs, i));
  REQUIRE(pairs.seqs.size() == 1);  // the oldest gave way when a third arrived
  CHECK(pairs.seqs[0] == std::make_pair(1u, 1u));
  CHECK(sync.pending() == 2);
}

TEST_CASE("late secondaries are kept in stamp order") {
  Pairs pairs;
  NearestStampSync<PoseStamped, Imu> sync(3 * kMs, 100, 4, pairs.handler());
  sync.add_secondary(stamped<Imu>(30 * kMs, 3));
  sync.add_secondary(stamped<Imu>(10 * kMs, 1));  // arrives late
  sync.add_primary(stamped<PoseStamped>(11 * kMs, 9));
  REQUIRE(pairs.seqs.size() == 1);
  CHECK(pairs.seqs[0] == std::make_pair(9u, 1u));
}

TEST_CASE("latest-of-each waits for every input, then fires on each arrival") {
  std::vector<std::pair<uint32_t, uint32_t>> calls;
  LatestOfEach<PoseStamped, Imu> latest(
      [&](const std::shared_ptr<const PoseStamped>& a, const std::shared_ptr<const Imu>& b) {
        calls.emplace_back(a->header().seq(), b->header().seq());
      });
  latest.set<0>(stamped<PoseStamped>(0, 1));
  CHECK(calls.empty());
  latest.set<1>(stamped<Imu>(0, 10));
  latest.set<0>(stamped<PoseStamped>(0, 2));
  latest.set<1>(stamped<Imu>(0, 11));
  CHECK(calls == std::vector<std::pair<uint32_t, uint32_t>>{{1, 10}, {2, 10}, {2, 11}});
}

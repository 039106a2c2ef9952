// Per-topic rates for /api/health (components/monitor_web/topic_rates.h).
#include <catch2/catch.hpp>

#include "components/monitor_web/topic_rates.h"

using flisp::monitor_web::TopicRates;
using namespace std::chrono_literals;

TEST_CASE("the rate is over the window's arrivals, and zero once the topic goes quiet") {
  TopicRates rates(2s);
  rates.add_topic("b/quiet");
  const auto t0 = TopicRates::Clock::time_point{} + 100s;
  for (int i = 0; i <= 50; ++i) rates.record("a/fast", t0 + i * 100ms);  // 10 Hz for 5 s
  rates.record_error("a/fast");
  auto s = rates.snapshot(t0 + 5s);
  REQUIRE(s.size() == 2);
  CHECK(s[0].topic == "a/fast");
  CHECK(s[0].messages == 51);
  CHECK(s[0].conversion_errors == 1);
  CHECK(s[0].rate_hz == Approx(10.0));
  CHECK(s[0].last_age_s == Approx(0.0));
  CHECK(s[1].topic == "b/quiet");
  CHECK(s[1].messages == 0);
  CHECK(s[1].last_age_s == -1.0);
  s = rates.snapshot(t0 + 8s);
  CHECK(s[0].rate_hz == 0.0);
  CHECK(s[0].last_age_s == Approx(3.0));
}

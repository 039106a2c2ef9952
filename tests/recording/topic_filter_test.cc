// Topic selection of `flisp record`: globs and exclusions.
#include <catch2/catch.hpp>

#include "components/recording/topic_filter.h"

using flisp::recording::glob_match;
using flisp::recording::TopicFilter;

TEST_CASE("glob patterns match whole topic names, '*' across '/'") {
  CHECK(glob_match("lidar/*", "lidar/points"));
  CHECK(glob_match("*/points", "uav/lidar/points"));
  CHECK(glob_match("lidar/point?", "lidar/points"));
  CHECK_FALSE(glob_match("lidar/point?", "lidar/point"));
  CHECK_FALSE(glob_match("lidar", "lidar/points"));
  CHECK(glob_match("*", ""));
  CHECK(glob_match("a*b*c", "axxbyyc"));
  CHECK_FALSE(glob_match("a*b*c", "axxbyy"));
}

TEST_CASE("exclusions win over selections") {
  const TopicFilter all(true, {}, {"flisp/*"});
  CHECK(all.selects("lidar/points"));
  CHECK_FALSE(all.selects("flisp/health"));
  const TopicFilter some(false, {"lidar/points", "ugv/*"}, {"ugv/debug*"});
  CHECK(some.selects("lidar/points"));
  CHECK(some.selects("ugv/plan"));
  CHECK_FALSE(some.selects("ugv/debug_cloud"));
  CHECK_FALSE(some.selects("uav/pose"));
  CHECK_FALSE(TopicFilter(false, {}, {}).selects("anything"));
}

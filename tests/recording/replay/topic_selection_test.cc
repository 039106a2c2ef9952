// Topic patterns, exclusions and renames of a replay
// (components/recording/replay/topic_selection.h), and their errors.
#include <catch2/catch.hpp>

#include "components/recording/replay/topic_selection.h"

namespace flisp::recording::replay {
namespace {

std::vector<RecordedTopic> recorded() {
  return {{"os/points", "flisp::msg::PointCloud#1", ""},
          {"os/imu", "flisp::msg::Imu#2", ""},
          {"ugv/odometry", "flisp::msg::Odometry#3", ""},
          {"gimbal/image", "flisp::msg::Image#4", ""}};
}

std::vector<std::string> names(const std::vector<PlayedTopic>& played) {
  std::vector<std::string> result;
  for (const PlayedTopic& topic : played) result.push_back(topic.name);
  return result;
}

TEST_CASE("without a filter every topic is played under its own name") {
  const auto played = select_topics(recorded(), {});
  CHECK(names(played) == std::vector<std::string>{"os/points", "os/imu", "ugv/odometry", "gimbal/image"});
  CHECK(played[2].source_index == 2);
  CHECK(played[2].recorded.dds_type_name == "flisp::msg::Odometry#3");
}

TEST_CASE("include patterns, then exclusions, pick topics") {
  TopicFilter filter;
  filter.include = {"os/*", "gimbal/image"};
  filter.exclude = {"*/imu"};
  CHECK(names(select_topics(recorded(), filter)) == std::vector<std::string>{"os/points", "gimbal/image"});
  CHECK(topic_matches("*", "a/b/c"));
  CHECK(topic_matches("os/?mu", "os/imu"));
  CHECK_FALSE(topic_matches("os/points", "os/points2"));
}

TEST_CASE("renames change the published name only") {
  TopicFilter filter;
  filter.renames = {parse_rename("os/points:=lidar/points"), parse_rename("os/imu:=os/points")};
  const auto played = select_topics(recorded(), filter);
  CHECK(names(played) == std::vector<std::string>{"lidar/points", "os/points", "ugv/odometry", "gimbal/image"});
  CHECK(played[0].recorded.topic == "os/points");
}

TEST_CASE("selection mistakes are errors naming the pattern and the recorded topics") {
  TopicFilter filter;
  SECTION("an include pattern matching nothing") {
    filter.include = {"os/pionts"};
    CHECK_THROWS_WITH(select_topics(recorded(), filter),
                      Catch::Contains("topic pattern 'os/pionts' matches no recorded topic; recorded: "
                                      "os/points, os/imu, ugv/odometry, gimbal/image"));
  }
  SECTION("an exclusion matching nothing") {
    filter.exclude = {"lidar/*"};
    CHECK_THROWS_WITH(select_topics(recorded(), filter), Catch::Contains("excluded pattern 'lidar/*'"));
  }
  SECTION("everything excluded") {
    filter.exclude = {"*"};
    CHECK_THROWS_WITH(select_topics(recorded(), filter), Catch::Contains("no recorded topic is left"));
  }
  SECTION("a rename of an unknown topic") {
    filter.renames = {parse_rename("os/cloud:=x")};
    CHECK_THROWS_WITH(select_topics(recorded(), filter), Catch::Contains("no recorded topic 'os/cloud'"));
  }
  SECTION("a rename of a topic that is not played") {
    filter.include = {"os/points"};
    filter.renames = {parse_rename("os/imu:=x")};
    CHECK_THROWS_WITH(select_topics(recorded(), filter), Catch::Contains("recorded but not played"));
  }
  SECTION("two topics under one name") {
    filter.renames = {parse_rename("os/imu:=os/points")};
    CHECK_THROWS_WITH(select_topics(recorded(), filter),
                      Catch::Contains("'os/points' and 'os/imu' would both be published as 'os/points'"));
  }
  SECTION("a topic renamed twice") {
    filter.renames = {parse_rename("os/imu:=a"), parse_rename("os/imu:=b")};
    CHECK_THROWS_WITH(select_topics(recorded(), filter), Catch::Contains("renamed twice"));
  }
  SECTION("malformed renames") {
    for (const char* text : {"os/points", ":=x", "os/points:=", "os/points=x"}) {
      CHECK_THROWS_WITH(parse_rename(text), Catch::Contains("must be FROM:=TO"));
    }
  }
}

}  // namespace
}  // namespace flisp::recording::replay

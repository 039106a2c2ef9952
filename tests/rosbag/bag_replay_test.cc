// Replay opens a ROS 1 bag as it opens MCAP (open_recording, by the file's
// magic): every importable topic under its bag name without the leading '/',
// the same messages as the bag source gives.
#include <catch2/catch.hpp>

#include <string>

#include "components/recording/replay/open_recording.h"
#include "components/rosbag/bag_source.h"
#include "tests/rosbag/bag_test_files.h"

namespace flisp::rosbag {
namespace {

TEST_CASE("open_recording plays a bag's PointCloud2 and Imu topics", "[rosbag][replay]") {
  for (const std::string& name : test::bag_names()) {
    DYNAMIC_SECTION(name) {
      const auto played = recording::replay::open_recording(test::bag_path(name));
      const auto bag = open_bag_source(test::bag_path(name), BagTopicSelection{});
      REQUIRE(played->topics().size() == 3);  // the std_msgs/String topic is left out
      for (std::size_t i = 0; i < bag->topics().size(); ++i) {
        CHECK(played->topics()[i].topic == bag->topics()[i].topic);
        CHECK(played->topics()[i].dds_type_name == bag->topics()[i].dds_type_name);
        CHECK(played->topics()[i].topic.front() != '/');
      }
      recording::RecordedMessage a;
      recording::RecordedMessage b;
      std::size_t messages = 0;
      while (bag->next(b)) {
        REQUIRE(played->next(a));
        CHECK(a.topic_index == b.topic_index);
        CHECK(a.log_time_ns == b.log_time_ns);
        CHECK(a.data == b.data);
        ++messages;
      }
      CHECK_FALSE(played->next(a));
      CHECK(messages == 30);
    }
  }
}

}  // namespace
}  // namespace flisp::rosbag

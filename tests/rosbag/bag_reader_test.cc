// BagReader and summarize_bag on bags python3-rosbag wrote: the same chunks,
// counts, times and compression as python's own reader reports; the same
// messages with the index or by scanning a bag without one.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "components/rosbag/bag_reader.h"
#include "components/rosbag/bag_summary.h"
#include "components/rosbag/bag_topic_selection.h"
#include "tests/rosbag/bag_test_files.h"
#include "tests/support/child_process.h"

namespace flisp::rosbag {
namespace {

using core::JsonNode;

const std::string& dir() {
  static const std::string path = flisp::test::make_temp_dir("flisp-rosbag-reader");
  return path;
}

// Every message of a bag: topic, time and ROS bytes, in the reader's order.
struct ReadMessage {
  std::string topic;
  int64_t time_ns;
  std::vector<uint8_t> data;
  bool operator==(const ReadMessage& other) const {
    return topic == other.topic && time_ns == other.time_ns && data == other.data;
  }
};

std::vector<ReadMessage> read_all(BagReader& bag) {
  std::vector<ReadMessage> messages;
  for (const BagIndexEntry& entry : bag.index()) {
    const BagMessage message = bag.read(entry);
    messages.push_back({message.connection->topic, message.time_ns,
                        std::vector<uint8_t>(message.data, message.data + message.size)});
  }
  return messages;
}

// The bag with index_pos 0 in its header: as rosbag leaves a bag it never closed.
std::string without_index(const std::string& bytes) {
  std::string changed = bytes;
  const std::size_t at = test::find_text(changed, "index_pos=") + 10;
  changed.replace(at, 8, std::string(8, '\0'));
  return changed;
}

uint64_t index_pos(const std::string& bytes) {
  const std::size_t at = test::find_text(bytes, "index_pos=") + 10;
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = value << 8 | static_cast<uint8_t>(bytes[at + i]);
  return value;
}

TEST_CASE("chunks, counts, times and compression match python's reader", "[rosbag][reader]") {
  for (const std::string& name : test::bag_names()) {
    INFO(name);
    const JsonNode want = test::expected(name).at("summary");
    const BagSummary summary = summarize_bag(test::bag_path(name));
    CHECK(summary.indexed);
    CHECK(summary.chunks == want.at("chunks").number);
    CHECK(summary.messages == want.at("messages").number);
    CHECK(std::abs(static_cast<double>(summary.start_ns) * 1e-9 - want.at("start_sec").number) < 1e-6);
    CHECK(std::abs(static_cast<double>(summary.end_ns) * 1e-9 - want.at("end_sec").number) < 1e-6);
    REQUIRE(summary.compression.size() == 1);
    CHECK(summary.compression.begin()->first == want.at("compression").text);
    CHECK(summary.compression.begin()->second.chunks == summary.chunks);
    const auto& topics = want.at("topics").members;
    REQUIRE(summary.topics.size() == topics.size());
    for (const BagTopicSummary& topic : summary.topics) {
      INFO(topic.topic);
      REQUIRE(topics.count(topic.topic) == 1);
      CHECK(topic.ros_type == topics.at(topic.topic).at("type").text);
      CHECK(topic.messages == topics.at(topic.topic).at("count").number);
      CHECK(topic.imports_as.empty() == (topic.topic == "/notes"));
    }
  }
}

TEST_CASE("bag info's rates and imports", "[rosbag][reader]") {
  const BagSummary summary = summarize_bag(test::bag_path("ouster_lz4"));
  std::ostringstream text;
  print_bag_summary(text, summary);
  INFO(text.str());
  CHECK_THAT(text.str(), Catch::Contains("/os1_cloud_node/points  sensor_msgs/PointCloud2  5 msgs  10.00 Hz  -> "
                                         "flisp::msg::PointCloud"));
  CHECK_THAT(text.str(), Catch::Contains("/notes  std_msgs/String  1 msgs  0.00 Hz  -> not imported"));
  CHECK_THAT(text.str(), Catch::Contains("compression: lz4 [3 chunks"));
  CHECK(is_ros_bag(test::bag_path("ouster_lz4")));
  CHECK_FALSE(is_ros_bag(test::bags_dir() + "/ouster_lz4.json"));
}

TEST_CASE("messages are in record-time order, equal times in file order", "[rosbag][reader]") {
  BagReader bag(test::bag_path("ouster_bz2"));
  const auto& index = bag.index();
  REQUIRE(index.size() == 31);
  for (std::size_t i = 1; i < index.size(); ++i) CHECK(index[i - 1].time_ns <= index[i].time_ns);
  std::vector<std::string> topics;
  for (const BagConnection& connection : bag.connections()) topics.push_back(connection.topic);
  CHECK(topics == std::vector<std::string>{"/os1_cloud_node/points", "/plain/points", "/os1_cloud_node/imu", "/notes"});
  CHECK(bag.connections()[0].md5sum == "1158d486dd51d683ce2f1be655c3c181");
  CHECK_THAT(bag.connections()[2].message_definition, Catch::Contains("geometry_msgs/Vector3 angular_velocity"));
}

TEST_CASE("a bag without an index reads the same by scanning its chunks", "[rosbag][reader]") {
  for (const std::string& name : test::bag_names()) {
    INFO(name);
    BagReader indexed(test::bag_path(name));
    const std::vector<ReadMessage> want = read_all(indexed);
    const std::string original = test::read_bytes(test::bag_path(name));
    const std::string bytes = without_index(original);
    // index_pos 0 with the index still there, and without it (as when rosbag
    // record dies before closing the bag).
    for (const std::string& variant : {bytes, bytes.substr(0, index_pos(original))}) {
      const std::string path = dir() + "/" + name + "_unindexed.bag";
      test::write_bytes(path, variant);
      BagReader scanned(path);
      CHECK_FALSE(scanned.indexed());
      CHECK(scanned.connections().size() == indexed.connections().size());
      CHECK(scanned.chunks().size() == indexed.chunks().size());
      CHECK(read_all(scanned) == want);
    }
  }
}

TEST_CASE("topic mappings: BAG_TOPIC[=OUR_TOPIC]", "[rosbag][selection]") {
  const BagTopicMapping full = parse_bag_topic_mapping("/os1_cloud_node/points=ugv/lidar/points");
  CHECK(full.bag_topic == "/os1_cloud_node/points");
  CHECK(full.topic == "ugv/lidar/points");
  const BagTopicMapping plain = parse_bag_topic_mapping("/os1_cloud_node/imu");
  CHECK(plain.bag_topic == "/os1_cloud_node/imu");
  CHECK(plain.topic == "os1_cloud_node/imu");
  CHECK(default_topic_name("//a/b") == "a/b");
  for (const char* bad : {"", "=x", "/a=", "/a=b=c", "/a b=c", "/"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_bag_topic_mapping(bad), Catch::Contains("expected BAG_TOPIC or BAG_TOPIC=OUR_TOPIC"));
  }
}

}  // namespace
}  // namespace flisp::rosbag

// The recorder behind `flisp record`, without DDS: queue, drops, splits, and
// the per-topic counts stored in each file's Metadata.
#include <catch2/catch.hpp>

#include <filesystem>

#include "components/recording/mcap_info.h"
#include "components/recording/mcap_source.h"
#include "components/recording/recorder.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;

namespace {

std::vector<uint8_t> payload(std::size_t size, uint8_t seed) {
  std::vector<uint8_t> data{0x00, 0x01, 0x00, 0x00};
  for (std::size_t i = 0; i < size; ++i) data.push_back(static_cast<uint8_t>(seed + i));
  return data;
}

const RecordedTopic kPoints{"lidar/points", "flisp::msg::PointCloud#0123", "module flisp { module msg { struct PointCloud { long x; }; }; };"};
const RecordedTopic kPose{"ugv/pose", "flisp::msg::Pose#4567", "module flisp { module msg { struct Pose { double x; }; }; };"};

std::string counts_of(const RecordingInfo& info, const std::string& topic) {
  for (const auto& [name, entries] : info.metadata) {
    if (name == "flisp.topic_counts") return entries.at(topic);
  }
  return "";
}

}  // namespace

TEST_CASE("recorded messages read back in order with their topics and counts") {
  const std::string dir = flisp::test::make_temp_dir("recorder");
  RecorderOptions options;
  options.output_path = dir + "/run.mcap";
  options.metadata = {{"command", "test"}};
  Recorder recorder(options);
  const std::size_t points = recorder.add_topic(kPoints, {{"reliable", "true"}});
  const std::size_t pose = recorder.add_topic(kPose, {});
  for (int i = 0; i < 100; ++i) {
    recorder.push(i % 4 == 0 ? pose : points, 1000 + i, 900 + i, payload(100 + static_cast<std::size_t>(i), static_cast<uint8_t>(i)));
  }
  recorder.close();
  REQUIRE(recorder.files() == std::vector<std::string>{dir + "/run.mcap"});
  const auto counts = recorder.counts();
  CHECK(counts[points].received == 75);
  CHECK(counts[points].written == 75);
  CHECK(counts[pose].written == 25);
  CHECK(counts[pose].dropped == 0);

  auto source = open_mcap_source(dir + "/run.mcap");
  REQUIRE(source->topics().size() == 2);
  CHECK(source->topics()[0].dds_type_name == kPoints.dds_type_name);
  CHECK(source->topics()[0].idl_text == kPoints.idl_text);
  RecordedMessage m;
  for (int i = 0; i < 100; ++i) {
    REQUIRE(source->next(m));
    CHECK(source->topics()[m.topic_index].topic == (i % 4 == 0 ? "ugv/pose" : "lidar/points"));
    CHECK(m.log_time_ns == 1000 + i);
    CHECK(m.publish_time_ns == 900 + i);
    CHECK(m.data == payload(100 + static_cast<std::size_t>(i), static_cast<uint8_t>(i)));
  }
  CHECK_FALSE(source->next(m));
  const RecordingInfo info = read_mcap_info(dir + "/run.mcap", false);
  CHECK(counts_of(info, "lidar/points") == "received=75 written=75 dropped=0 in_file=75");
  CHECK(info.topics[0].type == "flisp::msg::PointCloud");  // the schema is named as in the IDL
  std::filesystem::remove_all(dir);
}

TEST_CASE("a full queue drops and counts, it never blocks the pusher") {
  const std::string dir = flisp::test::make_temp_dir("recorder-drop");
  RecorderOptions options;
  options.output_path = dir + "/run.mcap";
  options.queue_max_bytes = 1000;  // less than one message: every push is dropped
  Recorder recorder(options);
  const std::size_t points = recorder.add_topic(kPoints, {});
  for (int i = 0; i < 10; ++i) recorder.push(points, i, i, payload(2000, 0));
  recorder.close();
  CHECK(recorder.counts()[points].received == 10);
  CHECK(recorder.counts()[points].dropped == 10);
  CHECK(recorder.counts()[points].written == 0);
  const RecordingInfo info = read_mcap_info(dir + "/run.mcap", true);
  CHECK(info.message_count == 0);
  CHECK(counts_of(info, "lidar/points") == "received=10 written=0 dropped=10 in_file=0");
  std::filesystem::remove_all(dir);
}

TEST_CASE("recordings split by size and by duration into indexed files") {
  const std::string dir = flisp::test::make_temp_dir("recorder-split");
  RecorderOptions options;
  options.output_path = dir + "/run.mcap";
  SECTION("by size") {
    options.split_size_bytes = 20000;
    options.writer.chunk_size = 4000;
    options.writer.compression = mcap::Compression::kNone;  // the split is by file size
  }
  SECTION("by duration") {
    options.split_duration_ns = 25;
  }
  {
    Recorder recorder(options);
    const std::size_t points = recorder.add_topic(kPoints, {});
    for (int i = 0; i < 100; ++i) recorder.push(points, i, i, payload(1000, static_cast<uint8_t>(i)));
    recorder.close();
    const auto files = recorder.files();
    REQUIRE(files.size() >= 3);
    CHECK(files[0] == dir + "/run_0.mcap");
    CHECK(files[1] == dir + "/run_1.mcap");
    if (options.split_duration_ns > 0) CHECK(files.size() == 4);
    uint64_t total = 0;
    int64_t last = -1;
    for (const std::string& file : files) {
      auto source = open_mcap_source(file);
      RecordedMessage m;
      while (source->next(m)) {
        CHECK(m.log_time_ns == last + 1);  // nothing lost or repeated across files
        last = m.log_time_ns;
        ++total;
      }
      const RecordingInfo info = read_mcap_info(file, false);
      CHECK_THAT(counts_of(info, "lidar/points"), Catch::Contains("in_file=" + std::to_string(info.message_count)));
    }
    CHECK(total == 100);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a chunk is written once it is older than max_chunk_age_ns, even if not full") {
  const std::string dir = flisp::test::make_temp_dir("recorder-age");
  RecorderOptions options;
  options.output_path = dir + "/run.mcap";
  options.max_chunk_age_ns = 50'000'000;  // 50 ms
  Recorder recorder(options);
  const std::size_t points = recorder.add_topic(kPoints, {});
  recorder.push(points, 1, 1, payload(100, 1));
  // The chunk reaches the file without close(): what a killed recorder leaves.
  REQUIRE(flisp::test::wait_until([&] { return recorder.bytes_written() > 300; }, std::chrono::seconds(10)));
  const RecordingInfo info = read_mcap_info(dir + "/run.mcap", false);  // no summary yet: a scan
  CHECK(info.message_count == 1);
  CHECK(info.chunk_count == 1);
  recorder.close();
  std::filesystem::remove_all(dir);
}

// Our MCAP writer's files read back by our reader: every message, byte for
// byte, in log-time order, with seek; the summary's figures; all compressions.
#include <catch2/catch.hpp>

#include <filesystem>

#include "components/recording/mcap_info.h"
#include "components/recording/mcap_reader.h"
#include "components/recording/mcap_source.h"
#include "tests/recording/mcap_test_files.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;

TEST_CASE("MCAP written with each compression reads back message for message") {
  const auto compression = GENERATE(mcap::Compression::kNone, mcap::Compression::kZstd, mcap::Compression::kLz4);
  const std::string dir = flisp::test::make_temp_dir("mcap-roundtrip");
  const std::string path = dir + "/test.mcap";
  const auto messages = test::test_messages(300);
  test::write_test_file(path, compression, messages);

  auto source = open_mcap_source(path);
  REQUIRE(source->topics().size() == 2);
  CHECK(source->topics()[0].topic == "a/points");
  CHECK(source->topics()[0].dds_type_name == "test::Points#00");  // from the channel metadata
  CHECK(source->topics()[1].dds_type_name == "test::Pose");      // from the schema name
  CHECK(source->topics()[1].idl_text == "module test { struct Pose { double x; }; };");
  CHECK(source->start_time_ns() == 1'000'000'000);
  CHECK(source->end_time_ns() == 1'000'000'000 + 299'000'000);

  RecordedMessage m;
  for (const auto& expected : messages) {
    REQUIRE(source->next(m));
    CHECK(m.topic_index == expected.channel);
    CHECK(m.log_time_ns == static_cast<int64_t>(expected.log_time));
    CHECK(m.publish_time_ns == static_cast<int64_t>(expected.publish_time));
    REQUIRE(m.data == expected.data);
  }
  CHECK_FALSE(source->next(m));

  source->seek(1'000'000'000 + 150'000'000);
  REQUIRE(source->next(m));
  CHECK(m.log_time_ns == 1'000'000'000 + 150'000'000);
  CHECK(m.data == messages[150].data);
  source->seek(0);
  REQUIRE(source->next(m));
  CHECK(m.data == messages[0].data);
  source->seek(INT64_MAX);
  CHECK_FALSE(source->next(m));

  const RecordingInfo info = read_mcap_info(path, false);
  CHECK(info.message_count == 300);
  CHECK(info.chunk_count > 5);
  CHECK(info.topics.size() == 2);
  CHECK(info.topics[0].message_count == 200);
  CHECK(info.topics[1].message_count == 100);
  REQUIRE(info.metadata.size() == 1);
  CHECK(info.metadata[0].second.at("key") == "value");
  const RecordingInfo verified = read_mcap_info(path, true);  // a full scan agrees
  CHECK(verified.message_count == 300);
  CHECK(verified.chunk_count == info.chunk_count);
  CHECK(verified.topics[0].message_count == 200);
  if (compression != mcap::Compression::kNone) CHECK(info.compressed_bytes < info.uncompressed_bytes);
  std::filesystem::remove_all(dir);
}

TEST_CASE("an MCAP file without messages is valid and empty") {
  const std::string dir = flisp::test::make_temp_dir("mcap-empty");
  test::write_test_file(dir + "/empty.mcap", mcap::Compression::kZstd, {});
  auto source = open_mcap_source(dir + "/empty.mcap");
  RecordedMessage m;
  CHECK_FALSE(source->next(m));
  CHECK(source->topics().size() == 2);
  CHECK(read_mcap_info(dir + "/empty.mcap", true).message_count == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("messages with equal log times come in the order they were written") {
  const std::string dir = flisp::test::make_temp_dir("mcap-ties");
  std::vector<test::TestMessage> messages = test::test_messages(6);
  for (auto& m : messages) m.log_time = 5000;  // all at once, channels 1 0 0 1 0 0
  test::write_test_file(dir + "/ties.mcap", mcap::Compression::kLz4, messages);
  auto source = open_mcap_source(dir + "/ties.mcap");
  RecordedMessage m;
  for (const auto& expected : messages) {
    REQUIRE(source->next(m));
    CHECK(m.topic_index == expected.channel);
    CHECK(m.data == expected.data);
  }
  std::filesystem::remove_all(dir);
}

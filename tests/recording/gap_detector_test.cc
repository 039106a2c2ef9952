// Gap detection from arrival times (components/recording/gap_detector.h) and
// the recorder's "flisp.gap" Metadata records.
#include <catch2/catch.hpp>

#include <filesystem>

#include "components/recording/gap_detector.h"
#include "components/recording/mcap_info.h"
#include "components/recording/mcap_source.h"
#include "components/recording/recorder.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;

namespace {

constexpr int64_t kMs = 1'000'000;

// Feeds `count` arrivals every `period_ns` from `start_ns`; returns the gaps they end.
std::vector<Gap> feed(GapDetector& detector, std::size_t topic, int64_t start_ns, int64_t period_ns, int count) {
  std::vector<Gap> gaps;
  for (int i = 0; i < count; ++i) {
    if (auto gap = detector.arrived(topic, start_ns + i * period_ns)) gaps.push_back(*gap);
  }
  return gaps;
}

std::vector<std::map<std::string, std::string>> gap_records(const std::string& path) {
  std::vector<std::map<std::string, std::string>> records;
  for (const auto& [name, entries] : read_mcap_info(path, true).metadata) {
    if (name == "flisp.gap") records.push_back(entries);
  }
  return records;
}

}  // namespace

TEST_CASE("a silence of many usual intervals is a gap, reported when the topic resumes") {
  GapDetector detector;  // factor 5, at least 0.5 s
  const std::size_t path = detector.add_topic("ugv/path");
  CHECK(feed(detector, path, 0, 100 * kMs, 20).empty());  // 10 Hz up to 1.9 s
  CHECK(detector.open_gaps(2'300 * kMs).empty());         // 0.4 s: not yet (5 × 0.1 s = 0.5 s)
  const auto open = detector.open_gaps(3'000 * kMs);
  REQUIRE(open.size() == 1);
  CHECK_FALSE(open[0].resumed);
  // Resumes at 6.9 s: the gap runs from the last message before to the first after.
  const auto gaps = feed(detector, path, 6'900 * kMs, 100 * kMs, 10);
  REQUIRE(gaps.size() == 1);
  CHECK(gaps[0].topic == "ugv/path");
  CHECK(gaps[0].resumed);
  CHECK(gaps[0].last_before_ns == 1'900 * kMs);
  CHECK(gaps[0].first_after_ns == 6'900 * kMs);
  CHECK(gaps[0].usual_interval_ns == 100 * kMs);
  CHECK(gaps[0].expected_missing() == 49);
  CHECK(detector.open_gaps(7'850 * kMs).empty());  // back to its rhythm
}

TEST_CASE("jitter, bursts and slow topics are no gaps; the gap does not become the rhythm") {
  GapOptions options;
  options.factor = 4.0;
  options.min_gap_ns = 300 * kMs;
  GapDetector detector(options);
  const std::size_t fast = detector.add_topic("fast");
  const std::size_t slow = detector.add_topic("slow");
  // 100 Hz with ±40 % jitter and a 0.2 s hiccup: below the 0.3 s floor.
  int64_t t = 0;
  for (int i = 0; i < 200; ++i) {
    t += (i % 2 ? 14 : 6) * kMs;
    CHECK_FALSE(detector.arrived(fast, t));
  }
  CHECK_FALSE(detector.arrived(fast, t + 200 * kMs));
  // 1 Hz: a 3 s silence is below 4 × 1 s.
  CHECK(feed(detector, slow, 0, 1'000 * kMs, 6).empty());
  CHECK_FALSE(detector.arrived(slow, 8'000 * kMs));
  // A real gap, then the burst of repaired samples: the usual interval stays 1 s.
  CHECK(detector.arrived(slow, 20'000 * kMs).has_value());
  for (int i = 1; i <= 5; ++i) CHECK_FALSE(detector.arrived(slow, 20'000 * kMs + i * kMs));
  const auto gaps = feed(detector, slow, 30'000 * kMs, 1'000 * kMs, 2);
  REQUIRE(gaps.size() == 1);
  CHECK(gaps[0].usual_interval_ns == 1'000 * kMs);
}

TEST_CASE("no gap before a topic has shown its rhythm, and none with factor 0") {
  GapDetector detector;
  const std::size_t topic = detector.add_topic("t");
  CHECK(feed(detector, topic, 0, 100 * kMs, 4).empty());  // 3 intervals: rhythm unknown
  CHECK(detector.open_gaps(60'000 * kMs).empty());
  CHECK_FALSE(detector.arrived(topic, 60'000 * kMs));

  GapOptions off;
  off.factor = 0.0;
  GapDetector disabled(off);
  const std::size_t other = disabled.add_topic("t");
  CHECK(feed(disabled, other, 0, 100 * kMs, 50).empty());
  CHECK_FALSE(disabled.arrived(other, 60'000 * kMs));
  CHECK(disabled.open_gaps(120'000 * kMs).empty());
}

TEST_CASE("the recorder writes a flisp.gap Metadata record per gap, open ones at the close") {
  const std::string dir = flisp::test::make_temp_dir("recorder-gaps");
  RecorderOptions options;
  options.output_path = dir + "/gaps.mcap";
  options.now_ns = [] { return 6'000 * kMs; };  // the close happens at 6 s
  Recorder recorder(options);
  const RecordedTopic idl{"", "flisp::msg::T#01", "module flisp { module msg { struct T { long x; }; }; };"};
  RecordedTopic status = idl, pose = idl;
  status.topic = "ugv/status";
  pose.topic = "ugv/pose";
  const std::size_t s = recorder.add_topic(status, {});
  const std::size_t p = recorder.add_topic(pose, {});
  // Both at 10 Hz for 2 s; status silent from 2 to 5 s (then until 5.9 s), pose from 2 s to the end.
  for (int i = 0; i < 20; ++i) {
    recorder.push(s, i * 100 * kMs, 0, {0, 1, 0, 0, 1});
    recorder.push(p, i * 100 * kMs, 0, {0, 1, 0, 0, 2});
  }
  for (int i = 0; i < 10; ++i) recorder.push(s, (5'000 + i * 100) * kMs, 0, {0, 1, 0, 0, 3});
  recorder.close();

  const auto gaps = recorder.gaps();
  REQUIRE(gaps.size() == 2);
  CHECK(gaps[0].topic == "ugv/status");
  CHECK(gaps[0].resumed);
  CHECK(gaps[1].topic == "ugv/pose");
  CHECK_FALSE(gaps[1].resumed);
  CHECK(gaps[1].first_after_ns == 6'000 * kMs);

  const auto records = gap_records(dir + "/gaps.mcap");
  REQUIRE(records.size() == 2);
  CHECK(records[0].at("topic") == "ugv/status");
  CHECK(records[0].at("last_before_ns") == std::to_string(1'900 * kMs));
  CHECK(records[0].at("first_after_ns") == std::to_string(5'000 * kMs));
  CHECK(records[0].at("silence_s") == "3.100");
  CHECK(records[0].at("usual_interval_s") == "0.100");
  CHECK(records[0].at("expected_missing") == "30");
  CHECK(records[0].at("resumed") == "true");
  CHECK(records[1].at("topic") == "ugv/pose");
  CHECK(records[1].at("resumed") == "false");
  // Every message is still there: marking a gap loses nothing.
  auto source = open_mcap_source(dir + "/gaps.mcap");
  RecordedMessage m;
  int messages = 0;
  while (source->next(m)) ++messages;
  CHECK(messages == 50);
  std::filesystem::remove_all(dir);
}

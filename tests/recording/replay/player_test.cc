// The replay's timing (components/recording/replay/player.h) on a hand-set
// clock: rate, start offset, duration, loop continuity, publish-time timing,
// pause, resume and single step, unpaced playback, and the status it reports.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "components/recording/replay/player.h"
#include "components/recording/replay/topic_selection.h"
#include "tests/recording/replay/memory_source.h"

namespace flisp::recording::replay::test {
namespace {

constexpr core::TimeNs kMs = 1'000'000;
constexpr core::TimeNs kS = 1'000'000'000;
constexpr core::TimeNs kRecordedAt = 1'700'000'000 * kS;  // the recording's first message
constexpr core::TimeNs kClockStart = 50 * kS;

std::vector<RecordedTopic> two_topics() {
  return {{"os/points", "flisp::msg::PointCloud#0000000000000001", "struct PointCloud {};"},
          {"os/imu", "flisp::msg::Imu#0000000000000002", "struct Imu {};"}};
}

// Clouds at 0, 100, 200 ms; IMU at 50, 150 ms.
MemorySource clouds_and_imu() {
  return MemorySource(two_topics(), {message_at(0, kRecordedAt, {1}),
                                     message_at(1, kRecordedAt + 50 * kMs, {2}),
                                     message_at(0, kRecordedAt + 100 * kMs, {3}),
                                     message_at(1, kRecordedAt + 150 * kMs, {4}),
                                     message_at(0, kRecordedAt + 200 * kMs, {5})});
}

std::vector<PlayedTopic> all_of(const MessageSource& source) {
  return select_topics(source.topics(), TopicFilter{});
}

// Polls at the clock's current time; returns the state and fills `out`.
PlayerState poll(Player& player, PlayedMessage& out, core::TimeNs* due = nullptr) {
  const PollResult result = player.poll(out);
  if (due != nullptr) *due = result.due_ns;
  return result.state;
}

// Plays everything by jumping the clock to each due time; returns
// (clock time, first data byte) of each message released.
std::vector<std::pair<core::TimeNs, uint8_t>> play_through(Player& player, ManualClock& clock,
                                                           std::size_t max_messages = 100) {
  std::vector<std::pair<core::TimeNs, uint8_t>> released;
  PlayedMessage message;
  while (released.size() < max_messages) {
    const PollResult result = player.poll(message);
    if (result.state == PlayerState::kFinished) break;
    if (result.state == PlayerState::kWaiting) {
      REQUIRE(result.due_ns > clock.now());
      clock.set(result.due_ns);
      continue;
    }
    REQUIRE(result.state == PlayerState::kMessage);
    released.emplace_back(clock.now(), message.message.data.at(0));
  }
  return released;
}

TEST_CASE("the first message is due at once, the others at their recorded intervals") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  Player player(source, all_of(source), PlayerOptions{}, clock);
  PlayedMessage message;
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(message.output == 0);
  CHECK(message.message.data == std::vector<uint8_t>{1});
  core::TimeNs due = 0;
  REQUIRE(poll(player, message, &due) == PlayerState::kWaiting);
  CHECK(due == kClockStart + 50 * kMs);
  clock.set(due - 1);
  CHECK(poll(player, message) == PlayerState::kWaiting);
  clock.set(due);
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(message.output == 1);
  CHECK(message.message.data == std::vector<uint8_t>{2});
  CHECK(message.message.log_time_ns == kRecordedAt + 50 * kMs);  // recorded times untouched

  const auto rest = play_through(player, clock);
  REQUIRE(rest.size() == 3);
  CHECK(rest[0] == std::make_pair(kClockStart + 100 * kMs, uint8_t{3}));
  CHECK(rest[2] == std::make_pair(kClockStart + 200 * kMs, uint8_t{5}));
  CHECK(poll(player, message) == PlayerState::kFinished);
  CHECK(player.status().finished);
  CHECK(player.status().messages == 5);
  CHECK(player.status().progress == Approx(1.0));
}

TEST_CASE("the rate scales the intervals") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  PlayerOptions options;
  SECTION("twice as fast") {
    options.rate = 2.0;
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock);
    REQUIRE(played.size() == 5);
    CHECK(played[1].first == kClockStart + 25 * kMs);
    CHECK(played[4].first == kClockStart + 100 * kMs);
  }
  SECTION("a quarter of the speed") {
    options.rate = 0.25;
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock);
    REQUIRE(played.size() == 5);
    CHECK(played[4].first == kClockStart + 800 * kMs);
  }
  SECTION("invalid rates are refused") {
    for (const double rate : {0.0, -1.0, std::nan("")}) {
      options.rate = rate;
      CHECK_THROWS_WITH(Player(source, all_of(source), options, clock),
                        Catch::Contains("must be a finite number > 0"));
    }
  }
}

TEST_CASE("a start offset skips the beginning and the duration ends the window") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  PlayerOptions options;
  options.start_offset_ns = 60 * kMs;  // between the first IMU sample and the second cloud
  SECTION("to the end") {
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock);
    REQUIRE(played.size() == 3);
    CHECK(played[0] == std::make_pair(kClockStart, uint8_t{3}));  // due at once
    CHECK(played[2] == std::make_pair(kClockStart + 100 * kMs, uint8_t{5}));
    CHECK(player.status().window_begin_ns == kRecordedAt + 60 * kMs);
  }
  SECTION("for a duration: messages before start + duration") {
    options.duration_ns = 90 * kMs;  // [60, 150) ms: the cloud at 100 ms, not the IMU sample at 150
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock);
    REQUIRE(played.size() == 1);
    CHECK(played[0].second == 3);
  }
  SECTION("an offset beyond the last message is refused") {
    options.start_offset_ns = 201 * kMs;
    CHECK_THROWS_WITH(Player(source, all_of(source), options, clock),
                      Catch::Contains("beyond the recording's last message (0.2 s after its first)"));
  }
}

TEST_CASE("looping keeps time running on across passes") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  PlayerOptions options;
  options.loop = true;
  SECTION("without a duration the period is the span plus one mean interval") {
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock, 11);
    REQUIRE(played.size() == 11);
    // 5 messages over 200 ms: mean interval 50 ms, period 250 ms.
    CHECK(played[5] == std::make_pair(kClockStart + 250 * kMs, uint8_t{1}));
    CHECK(played[6] == std::make_pair(kClockStart + 300 * kMs, uint8_t{2}));
    CHECK(played[10] == std::make_pair(kClockStart + 500 * kMs, uint8_t{1}));
    CHECK(player.status().loops_completed == 2);
    CHECK_FALSE(player.status().finished);
  }
  SECTION("with a duration the period is the duration") {
    options.duration_ns = 120 * kMs;  // 0, 50, 100 ms
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock, 7);
    REQUIRE(played.size() == 7);
    CHECK(played[3] == std::make_pair(kClockStart + 120 * kMs, uint8_t{1}));
    CHECK(played[5] == std::make_pair(kClockStart + 220 * kMs, uint8_t{3}));
    CHECK(played[6] == std::make_pair(kClockStart + 240 * kMs, uint8_t{1}));
  }
  SECTION("with a start offset each pass starts there again") {
    options.start_offset_ns = 150 * kMs;  // 150, 200 ms: period 50 + 50
    Player player(source, all_of(source), options, clock);
    const auto played = play_through(player, clock, 4);
    REQUIRE(played.size() == 4);
    CHECK(played[2] == std::make_pair(kClockStart + 100 * kMs, uint8_t{4}));
    CHECK(played[3] == std::make_pair(kClockStart + 150 * kMs, uint8_t{5}));
  }
  SECTION("a single message repeats every kDegenerateLoopPeriodNs") {
    MemorySource one(two_topics(), {message_at(0, kRecordedAt, {9})});
    Player player(one, all_of(one), options, clock);
    const auto played = play_through(player, clock, 3);
    REQUIRE(played.size() == 3);
    CHECK(played[2].first == kClockStart + 2 * kDegenerateLoopPeriodNs);
  }
}

TEST_CASE("publish-time timing paces by the writers' timestamps") {
  // Log times evenly spaced; publish times 10 ms then 90 ms apart.
  MemorySource source(two_topics(), {message_at(0, kRecordedAt, {1}, 7 * kS),
                                     message_at(0, kRecordedAt + 50 * kMs, {2}, 7 * kS + 10 * kMs),
                                     message_at(0, kRecordedAt + 100 * kMs, {3}, 7 * kS + 100 * kMs)});
  ManualClock clock(kClockStart);
  PlayerOptions options;
  options.timing = parse_timing_source("publish_time");
  Player player(source, all_of(source), options, clock);
  const auto played = play_through(player, clock);
  REQUIRE(played.size() == 3);
  CHECK(played[1].first == kClockStart + 10 * kMs);
  CHECK(played[2].first == kClockStart + 100 * kMs);
  CHECK_THROWS_WITH(parse_timing_source("wall"), Catch::Contains("log_time or publish_time"));
}

TEST_CASE("pause holds the playback, resume goes on where it stopped, step releases one message") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  Player player(source, all_of(source), PlayerOptions{}, clock);
  PlayedMessage message;
  REQUIRE(poll(player, message) == PlayerState::kMessage);  // 0 ms

  clock.advance(20 * kMs);
  player.pause();
  CHECK(player.paused());
  clock.advance(10 * kS);
  CHECK(poll(player, message) == PlayerState::kPaused);
  CHECK(player.status().paused);

  player.resume();  // at position 20 ms: the IMU sample at 50 ms is 30 ms away
  core::TimeNs due = 0;
  REQUIRE(poll(player, message, &due) == PlayerState::kWaiting);
  CHECK(due == clock.now() + 30 * kMs);

  player.step();  // pauses and releases the next message at once
  CHECK(player.paused());
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(message.message.data == std::vector<uint8_t>{2});
  CHECK(poll(player, message) == PlayerState::kPaused);  // one message per step
  player.step();
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(message.message.data == std::vector<uint8_t>{3});  // the cloud at 100 ms

  clock.advance(3 * kS);
  player.toggle_pause();  // resume from the stepped-to position, 100 ms
  CHECK_FALSE(player.paused());
  REQUIRE(poll(player, message, &due) == PlayerState::kWaiting);
  CHECK(due == clock.now() + 50 * kMs);
}

TEST_CASE("pausing behind schedule keeps the next message and drops the backlog") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  Player player(source, all_of(source), PlayerOptions{}, clock);
  PlayedMessage message;
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  REQUIRE(poll(player, message) == PlayerState::kWaiting);  // the IMU sample at 50 ms is read ahead
  clock.advance(180 * kMs);  // the caller stalled: 50, 100 and 150 ms are overdue
  player.pause();
  player.resume();
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(message.message.data == std::vector<uint8_t>{2});
  core::TimeNs due = 0;
  REQUIRE(poll(player, message, &due) == PlayerState::kWaiting);
  CHECK(due == clock.now() + 50 * kMs);  // paced again from the kept message, no burst
}

TEST_CASE("released late, a message reports its lag") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  Player player(source, all_of(source), PlayerOptions{}, clock);
  PlayedMessage message;
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  clock.advance(70 * kMs);
  REQUIRE(poll(player, message) == PlayerState::kMessage);
  CHECK(player.status().lag_ns == 20 * kMs);
  CHECK(player.status().last_log_time_ns == kRecordedAt + 50 * kMs);
  CHECK(player.status().progress == Approx(0.25));
}

TEST_CASE("unpaced playback releases every message at once") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  PlayerOptions options;
  options.paced = false;
  Player player(source, all_of(source), options, clock);
  PlayedMessage message;
  for (uint8_t expected = 1; expected <= 5; ++expected) {
    REQUIRE(poll(player, message) == PlayerState::kMessage);
    CHECK(message.message.data.at(0) == expected);
  }
  CHECK(poll(player, message) == PlayerState::kFinished);
}

TEST_CASE("only the selected topics are played, on their output index") {
  MemorySource source = clouds_and_imu();
  ManualClock clock(kClockStart);
  TopicFilter filter;
  filter.include = {"os/imu"};
  filter.renames = {parse_rename("os/imu:=replay/imu")};
  Player player(source, select_topics(source.topics(), filter), PlayerOptions{}, clock);
  REQUIRE(player.topics().size() == 1);
  CHECK(player.topics()[0].name == "replay/imu");
  PlayedMessage message;
  REQUIRE(poll(player, message) == PlayerState::kMessage);  // the IMU sample at 50 ms, due at once
  CHECK(message.output == 0);
  CHECK(message.message.topic_index == 1);
  CHECK(message.message.data == std::vector<uint8_t>{2});
  core::TimeNs due = 0;
  REQUIRE(poll(player, message, &due) == PlayerState::kWaiting);
  CHECK(due == kClockStart + 100 * kMs);
}

TEST_CASE("an empty recording finishes at once") {
  MemorySource empty(two_topics(), {});
  ManualClock clock(kClockStart);
  PlayerOptions options;
  options.loop = true;
  Player player(empty, all_of(empty), options, clock);
  PlayedMessage message;
  CHECK(poll(player, message) == PlayerState::kFinished);
}

}  // namespace
}  // namespace flisp::recording::replay::test

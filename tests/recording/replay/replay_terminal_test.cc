// What `flisp replay` shows and the keys it takes (status_line.h, keyboard.h),
// on the player over an in-memory recording.
#include <catch2/catch.hpp>

#include "components/recording/replay/keyboard.h"
#include "components/recording/replay/player.h"
#include "components/recording/replay/status_line.h"
#include "tests/recording/replay/memory_source.h"

namespace flisp::recording::replay::test {
namespace {

constexpr core::TimeNs kS = 1'000'000'000;

MemorySource four_seconds() {
  return MemorySource({{"os/imu", "flisp::msg::Imu#1", ""}},
                      {message_at(0, 100 * kS), message_at(0, 101 * kS), message_at(0, 104 * kS)});
}

TEST_CASE("the status line shows state, position, progress, rate, pass and messages") {
  MemorySource source = four_seconds();
  ManualClock clock(0);
  PlayerOptions options;
  options.rate = 2.0;
  options.loop = true;
  Player player(source, select_topics(source.topics(), {}), options, clock);
  PlayedMessage message;
  REQUIRE(player.poll(message).state == PlayerState::kMessage);
  clock.set(kS / 2);
  REQUIRE(player.poll(message).state == PlayerState::kMessage);  // 101 s, due at 0.5 s at rate 2
  CHECK(format_status(player.status(), true) ==
        "playing     1.00 / 4.00 s   25.0 %  rate 2x  loop 1  2 msgs  lag 0 ms");
  player.pause();
  CHECK_THAT(format_status(player.status(), false), Catch::StartsWith("paused      1.00 / 4.00 s"));
  CHECK_THAT(format_status(player.status(), false), !Catch::Contains("loop"));
}

TEST_CASE("space pauses and resumes, s steps, q and Ctrl-C quit, other keys do nothing") {
  MemorySource source = four_seconds();
  ManualClock clock(0);
  Player player(source, select_topics(source.topics(), {}), PlayerOptions{}, clock);
  CHECK(apply_key(' ', player) == KeyResult::kContinue);
  CHECK(player.paused());
  CHECK(apply_key(' ', player) == KeyResult::kContinue);
  CHECK_FALSE(player.paused());
  CHECK(apply_key('s', player) == KeyResult::kContinue);
  CHECK(player.paused());
  PlayedMessage message;
  CHECK(player.poll(message).state == PlayerState::kMessage);
  CHECK(player.poll(message).state == PlayerState::kPaused);
  CHECK(apply_key('x', player) == KeyResult::kContinue);
  CHECK(player.paused());
  CHECK(apply_key('q', player) == KeyResult::kQuit);
  CHECK(apply_key('\x03', player) == KeyResult::kQuit);
}

}  // namespace
}  // namespace flisp::recording::replay::test

// The replay's timing: takes the messages of a MessageSource in order and
// releases each when its time has come on a core::Clock, at the recording's
// pace scaled by a rate, from a start offset, for a duration, looped, with
// pause, resume and single step. No DDS, no sleeping: the caller polls and
// waits (the CLI until the returned due time, the component on its timer), so
// a fake clock tests it exactly.
//
//   Player player(*source, select_topics(source->topics(), filter), options, clock);
//   PlayedMessage message;
//   for (;;) {
//     const PollResult result = player.poll(message);
//     if (result.state == PlayerState::kFinished) break;
//     if (result.state == PlayerState::kMessage) publish(message);
//     else wait_until(result.due_ns);  // kWaiting; kPaused: wait for a key
//   }
//
// Playback position: the time of a message (log or publish time) minus that of
// the first message played, plus, in the k-th repetition of a loop, k loop
// periods, so time runs on across loops. A message is due at
//   anchor_clock + (position - anchor_position) / rate,
// anchored at the first poll (the first message is due at once) and again at
// each resume. A message due in the past (the caller fell behind, or publish
// times out of order) is released at once; messages are never reordered.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/recording/message_source.h"
#include "components/recording/replay/topic_selection.h"
#include "core/clock.h"

namespace flisp::recording::replay {

/// Which recorded time paces the replay.
enum class TimingSource {
  kLogTime,      ///< when the recorder received each message (the default)
  kPublishTime,  ///< the writer's source timestamp
};

/// "log_time" / "publish_time" (as the CLI and the component spell them).
TimingSource parse_timing_source(const std::string& text);

struct PlayerOptions {
  double rate = 1.0;                 ///< speed factor: 2 plays twice as fast; > 0
  bool paced = true;                 ///< false: each message as soon as polled (benchmarks)
  core::TimeNs start_offset_ns = 0;  ///< log time skipped from the recording's first message
  core::TimeNs duration_ns = 0;      ///< log time played from the start offset; 0 = to the end
  bool loop = false;                 ///< start over at the start offset after the window
  TimingSource timing = TimingSource::kLogTime;

  /// "" when valid, else what is wrong ("rate 0 must be a finite number > 0").
  std::string validate() const;
};

/// Loop period when the first pass gives none: a single message, or all at one time.
constexpr core::TimeNs kDegenerateLoopPeriodNs = 1'000'000'000;

struct PlayedMessage {
  std::size_t output = 0;    ///< index into Player::topics()
  RecordedMessage message;   ///< as recorded (topic_index into the source's topics)
};

enum class PlayerState {
  kMessage,   ///< a message was released into the caller's PlayedMessage
  kWaiting,   ///< the next message is due at PollResult::due_ns
  kPaused,    ///< paused: nothing is released until resume() or step()
  kFinished,  ///< the window is played (and not looped)
};

struct PollResult {
  PlayerState state = PlayerState::kFinished;
  core::TimeNs due_ns = 0;  ///< kWaiting: clock time at which the next message is due
};

struct PlayerStatus {
  core::TimeNs recording_start_ns = 0;  ///< log time of the recording's first message
  core::TimeNs window_begin_ns = 0;     ///< log time where each pass starts
  core::TimeNs window_end_ns = 0;       ///< log time where each pass ends (the last message at most)
  core::TimeNs last_log_time_ns = 0;    ///< log time of the last message released (0: none yet)
  double progress = 0.0;                ///< of the window in the current pass, 0..1
  uint64_t messages = 0;                ///< released so far
  uint64_t loops_completed = 0;         ///< passes over the window started again
  double rate = 1.0;
  bool paused = false;
  bool finished = false;
  core::TimeNs lag_ns = 0;  ///< how late against its due time the last message was released
};

class Player {
 public:
  /// Plays `topics` (select_topics() of `source.topics()`) of `source`, which
  /// must outlive the player, by `clock`. Seeks the source to the start offset.
  /// Throws std::invalid_argument on invalid options or a start offset beyond
  /// the recording's last message; source errors (std::runtime_error naming the
  /// file and offset) pass through here and from poll().
  Player(MessageSource& source, std::vector<PlayedTopic> topics, const PlayerOptions& options,
         const core::Clock& clock);

  /// Releases the next message into `message` if it is due (kMessage), else
  /// says when it will be (kWaiting), or that the player is paused or done.
  /// The first call starts the playback clock.
  PollResult poll(PlayedMessage& message);

  void pause();
  void resume();
  void toggle_pause() { paused_ ? resume() : pause(); }
  bool paused() const { return paused_; }
  /// Pauses (if playing) and lets the next poll release the next message at
  /// once; a later resume() goes on from that message's position.
  void step();

  const std::vector<PlayedTopic>& topics() const { return topics_; }
  PlayerStatus status() const;

 private:
  void start_clock_if_needed(core::TimeNs now);
  core::TimeNs position_at(core::TimeNs now) const;
  core::TimeNs due_time(core::TimeNs position) const;
  bool fetch_next();           // fills pending_; false when the playback is over
  bool start_next_pass();      // at the end of a pass: seek back, or finish
  core::TimeNs timing_of(const RecordedMessage& message) const;
  void release(PlayedMessage& message);

  MessageSource& source_;
  std::vector<PlayedTopic> topics_;
  std::vector<std::optional<std::size_t>> output_of_source_;  // source topic index -> output
  PlayerOptions options_;
  const core::Clock& clock_;

  core::TimeNs window_begin_ns_ = 0;
  core::TimeNs window_end_ns_ = 0;  // exclusive bound when a duration is given
  bool window_bounded_ = false;

  // Timing across passes.
  bool started_ = false;
  core::TimeNs anchor_clock_ns_ = 0;
  core::TimeNs anchor_position_ns_ = 0;
  std::optional<core::TimeNs> first_timing_ns_;  // of the first message played
  core::TimeNs max_timing_in_first_pass_ns_ = 0;
  uint64_t messages_in_first_pass_ = 0;
  core::TimeNs loop_period_ns_ = 0;
  uint64_t pass_ = 0;

  // The next message, read ahead, with its position.
  std::optional<PlayedMessage> pending_;
  core::TimeNs pending_position_ns_ = 0;
  RecordedMessage read_buffer_;
  bool finished_ = false;

  bool paused_ = false;
  core::TimeNs paused_position_ns_ = 0;
  bool step_requested_ = false;

  uint64_t messages_ = 0;
  core::TimeNs last_log_time_ns_ = 0;
  core::TimeNs lag_ns_ = 0;
};

}  // namespace flisp::recording::replay

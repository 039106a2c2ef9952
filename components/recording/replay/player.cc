#include "components/recording/replay/player.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace flisp::recording::replay {

namespace {

std::string seconds_text(core::TimeNs ns) {
  std::string text = std::to_string(core::ns_to_seconds(ns));
  text.erase(text.find_last_not_of('0') + 1);  // "1.500000" -> "1.5"
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text + " s";
}

// delta * factor in ns; exact for the common factor 1 (no round trip through double).
core::TimeNs scaled(core::TimeNs delta, double factor) {
  if (factor == 1.0) return delta;
  return static_cast<core::TimeNs>(std::llround(static_cast<double>(delta) * factor));
}

}  // namespace

TimingSource parse_timing_source(const std::string& text) {
  if (text == "log_time") return TimingSource::kLogTime;
  if (text == "publish_time") return TimingSource::kPublishTime;
  throw std::invalid_argument("timing '" + text + "' must be log_time or publish_time");
}

std::string PlayerOptions::validate() const {
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    return "rate " + std::to_string(rate) + " must be a finite number > 0";
  }
  if (start_offset_ns < 0) return "start offset " + seconds_text(start_offset_ns) + " must be >= 0";
  if (duration_ns < 0) return "duration " + seconds_text(duration_ns) + " must be >= 0 (0 = to the end)";
  return "";
}

Player::Player(MessageSource& source, std::vector<PlayedTopic> topics, const PlayerOptions& options,
               const core::Clock& clock)
    : source_(source), topics_(std::move(topics)), options_(options), clock_(clock) {
  const std::string problem = options_.validate();
  if (!problem.empty()) throw std::invalid_argument(problem);
  output_of_source_.resize(source_.topics().size());
  for (std::size_t output = 0; output < topics_.size(); ++output) {
    const std::size_t index = topics_[output].source_index;
    if (index >= output_of_source_.size()) {
      throw std::invalid_argument("played topic '" + topics_[output].name + "' has source index " +
                                  std::to_string(index) + " but the recording has " +
                                  std::to_string(output_of_source_.size()) + " topics");
    }
    output_of_source_[index] = output;
  }
  const core::TimeNs first = source_.start_time_ns();
  const core::TimeNs last = source_.end_time_ns();
  window_begin_ns_ = first + options_.start_offset_ns;
  if (window_begin_ns_ > last) {
    throw std::invalid_argument("start offset " + seconds_text(options_.start_offset_ns) +
                                " is beyond the recording's last message (" +
                                seconds_text(last - first) + " after its first)");
  }
  window_bounded_ = options_.duration_ns > 0;
  window_end_ns_ = window_bounded_ ? window_begin_ns_ + options_.duration_ns : last;
  source_.seek(window_begin_ns_);
}

void Player::start_clock_if_needed(core::TimeNs now) {
  if (started_) return;
  started_ = true;
  anchor_clock_ns_ = now;
  anchor_position_ns_ = 0;
}

core::TimeNs Player::position_at(core::TimeNs now) const {
  return anchor_position_ns_ + scaled(now - anchor_clock_ns_, options_.rate);
}

core::TimeNs Player::due_time(core::TimeNs position) const {
  return anchor_clock_ns_ + scaled(position - anchor_position_ns_, 1.0 / options_.rate);
}

core::TimeNs Player::timing_of(const RecordedMessage& message) const {
  return options_.timing == TimingSource::kLogTime ? message.log_time_ns : message.publish_time_ns;
}

PollResult Player::poll(PlayedMessage& message) {
  const core::TimeNs now = clock_.now();
  start_clock_if_needed(now);
  if (finished_) return {PlayerState::kFinished, 0};
  if (!pending_ && !fetch_next()) {
    finished_ = true;
    return {PlayerState::kFinished, 0};
  }
  if (paused_) {
    if (!step_requested_) return {PlayerState::kPaused, 0};
    step_requested_ = false;
    paused_position_ns_ = std::max(paused_position_ns_, pending_position_ns_);
    lag_ns_ = 0;
    release(message);
    return {PlayerState::kMessage, 0};
  }
  if (options_.paced) {
    const core::TimeNs due = due_time(pending_position_ns_);
    if (now < due) return {PlayerState::kWaiting, due};
    lag_ns_ = now - due;
  } else {
    lag_ns_ = 0;
  }
  release(message);
  return {PlayerState::kMessage, 0};
}

void Player::release(PlayedMessage& message) {
  message = std::move(*pending_);
  pending_.reset();
  ++messages_;
  last_log_time_ns_ = message.message.log_time_ns;
}

bool Player::fetch_next() {
  for (;;) {
    if (!source_.next(read_buffer_) ||
        (window_bounded_ && read_buffer_.log_time_ns >= window_end_ns_)) {
      if (!start_next_pass()) return false;
      continue;
    }
    const std::size_t index = read_buffer_.topic_index;
    if (index >= output_of_source_.size()) {
      throw std::runtime_error("recorded message at log time " + std::to_string(read_buffer_.log_time_ns) +
                               " ns names topic index " + std::to_string(index) + " of " +
                               std::to_string(output_of_source_.size()) + " topics");
    }
    if (!output_of_source_[index]) continue;
    const core::TimeNs timing = timing_of(read_buffer_);
    if (!first_timing_ns_) first_timing_ns_ = timing;
    if (pass_ == 0) {
      ++messages_in_first_pass_;
      max_timing_in_first_pass_ns_ =
          messages_in_first_pass_ == 1 ? timing : std::max(max_timing_in_first_pass_ns_, timing);
    }
    pending_position_ns_ =
        timing - *first_timing_ns_ + static_cast<core::TimeNs>(pass_) * loop_period_ns_;
    pending_ = PlayedMessage{*output_of_source_[index], std::move(read_buffer_)};
    read_buffer_ = RecordedMessage{};
    return true;
  }
}

bool Player::start_next_pass() {
  if (!options_.loop || messages_in_first_pass_ == 0) return false;
  if (pass_ == 0) {
    // The next pass starts one mean message interval after the last message of
    // this one (with a duration: exactly one duration later), so time runs on.
    const core::TimeNs span = max_timing_in_first_pass_ns_ - *first_timing_ns_;
    if (window_bounded_) {
      loop_period_ns_ = options_.duration_ns;
    } else if (messages_in_first_pass_ >= 2 && span > 0) {
      loop_period_ns_ = span + span / static_cast<core::TimeNs>(messages_in_first_pass_ - 1);
    } else {
      loop_period_ns_ = kDegenerateLoopPeriodNs;
    }
  }
  ++pass_;
  source_.seek(window_begin_ns_);
  return true;
}

void Player::pause() {
  const core::TimeNs now = clock_.now();
  start_clock_if_needed(now);
  if (paused_) return;
  paused_position_ns_ = position_at(now);
  // Behind schedule, the message not yet released stays next: resuming does
  // not skip it, and the backlog is not released in a burst.
  if (pending_) paused_position_ns_ = std::min(paused_position_ns_, pending_position_ns_);
  paused_ = true;
}

void Player::resume() {
  if (!paused_) return;
  anchor_clock_ns_ = clock_.now();
  anchor_position_ns_ = paused_position_ns_;
  paused_ = false;
  step_requested_ = false;
}

void Player::step() {
  pause();
  step_requested_ = true;
}

PlayerStatus Player::status() const {
  PlayerStatus status;
  status.recording_start_ns = source_.start_time_ns();
  status.window_begin_ns = window_begin_ns_;
  status.window_end_ns = std::min(window_end_ns_, source_.end_time_ns());
  status.last_log_time_ns = last_log_time_ns_;
  status.messages = messages_;
  status.loops_completed = pass_;
  status.rate = options_.rate;
  status.paused = paused_;
  status.finished = finished_;
  status.lag_ns = lag_ns_;
  if (messages_ > 0) {
    const core::TimeNs span = status.window_end_ns - window_begin_ns_;
    status.progress =
        span > 0 ? std::clamp(static_cast<double>(last_log_time_ns_ - window_begin_ns_) /
                                  static_cast<double>(span),
                              0.0, 1.0)
                 : 1.0;
  }
  return status;
}

}  // namespace flisp::recording::replay

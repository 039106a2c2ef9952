#include "components/recording/recorder.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "components/recording/recorded_channel.h"

namespace flisp::recording {

namespace {

int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string seconds_text(int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", static_cast<double>(ns) * 1e-9);
  return text;
}

}  // namespace

Recorder::Recorder(RecorderOptions options) : options_(std::move(options)), gap_detector_(options_.gaps) {
  if (!options_.now_ns) options_.now_ns = system_now_ns;
  open_file();
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() {
  try {
    close();
  } catch (const std::exception&) {
    // Reported by close() to callers that call it; a destructor cannot.
  }
}

std::string Recorder::file_name(std::size_t index) const {
  if (options_.split_size_bytes == 0 && options_.split_duration_ns == 0) return options_.output_path;
  const std::string& path = options_.output_path;
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = has_ext ? path.substr(0, dot) : path;
  return stem + "_" + std::to_string(index) + (has_ext ? path.substr(dot) : ".mcap");
}

std::size_t Recorder::add_topic(const RecordedTopic& topic, const std::map<std::string, std::string>& channel_metadata) {
  std::lock_guard<std::mutex> lock(mutex_);
  Topic t;
  t.topic = topic;
  t.channel_metadata = channel_metadata;
  t.counts.topic = topic.topic;
  topics_.push_back(std::move(t));
  gap_detector_.add_topic(topic.topic);
  wake_.notify_one();
  return topics_.size() - 1;
}

void Recorder::push(std::size_t topic, int64_t log_time_ns, int64_t publish_time_ns, std::vector<uint8_t>&& data) {
  std::lock_guard<std::mutex> lock(mutex_);
  Topic& t = topics_.at(topic);
  ++t.counts.received;
  if (closing_ || queued_bytes_ + data.size() > options_.queue_max_bytes) {
    ++t.counts.dropped;
    return;
  }
  queued_bytes_ += data.size();
  queue_.push_back({topic, log_time_ns, publish_time_ns, std::move(data)});
  wake_.notify_one();
}

std::vector<TopicCounts> Recorder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicCounts> result;
  for (const Topic& t : topics_) result.push_back(t.counts);
  return result;
}

std::vector<std::string> Recorder::files() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return files_;
}

uint64_t Recorder::bytes_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_written_;
}

std::vector<Gap> Recorder::gaps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gaps_;
}

std::string Recorder::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void Recorder::open_file() {
  std::string name;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    name = file_name(files_.size());
  }
  writer_ = std::make_unique<mcap::McapWriter>(name, options_.writer);
  std::lock_guard<std::mutex> lock(mutex_);
  files_.push_back(name);
  channel_of_topic_.clear();
  file_first_time_ns_ = -1;
  for (Topic& t : topics_) t.written_in_file = 0;
}

// Counts are those of the whole recording up to this file's end; "in_file"
// is this file's share (they differ once a recording is split).
void Recorder::close_file() {
  std::map<std::string, std::string> counts;
  std::map<std::string, std::string> recording = options_.metadata;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Topic& t : topics_) {
      counts[t.topic.topic] = "received=" + std::to_string(t.counts.received) +
                              " written=" + std::to_string(t.counts.written) +
                              " dropped=" + std::to_string(t.counts.dropped) +
                              " in_file=" + std::to_string(t.written_in_file);
    }
    recording["file_index"] = std::to_string(files_.size() - 1);
  }
  add_new_channels();
  if (closing_file_for_good_) {
    std::vector<Gap> open;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open = gap_detector_.open_gaps(options_.now_ns());
    }
    for (const Gap& gap : open) mark_gap(gap);
  }
  writer_->add_metadata("flisp.recording", recording);
  writer_->add_metadata("flisp.topic_counts", counts);
  writer_->close();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    earlier_files_bytes_ += writer_->file_bytes();
    bytes_written_ = earlier_files_bytes_;
  }
  writer_.reset();
}

// Every topic known gets its channel, in the order topics were added, also
// those without messages yet (so that the file lists what was subscribed).
void Recorder::add_new_channels() {
  std::vector<std::pair<std::size_t, Topic>> added;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = channel_of_topic_.size(); i < topics_.size(); ++i) added.emplace_back(i, topics_[i]);
  }
  for (const auto& [index, t] : added) {
    channel_of_topic_[index] = add_recorded_channel(*writer_, t.topic, t.channel_metadata);
  }
}

void Recorder::write(const Queued& message) {
  const bool split_by_size = options_.split_size_bytes > 0 && writer_->bytes_written() >= options_.split_size_bytes;
  const bool split_by_time = options_.split_duration_ns > 0 && file_first_time_ns_ >= 0 &&
                             message.log_time_ns - file_first_time_ns_ >= options_.split_duration_ns;
  if (split_by_size || split_by_time) {
    close_file();
    open_file();
  }
  add_new_channels();
  const uint16_t channel = channel_of_topic_.at(message.topic);
  uint32_t sequence = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sequence = topics_[message.topic].sequence++;
  }
  writer_->write_message(channel, sequence, static_cast<uint64_t>(message.log_time_ns),
                         static_cast<uint64_t>(message.publish_time_ns), message.data.data(), message.data.size());
  if (file_first_time_ns_ < 0) file_first_time_ns_ = message.log_time_ns;
  std::optional<Gap> gap;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Topic& t = topics_[message.topic];
    ++t.counts.written;
    ++t.written_in_file;
    bytes_written_ = earlier_files_bytes_ + writer_->file_bytes();
    gap = gap_detector_.arrived(message.topic, message.log_time_ns);
  }
  if (gap) mark_gap(*gap);
}

// Written at once (not at the close) so that a recorder killed later keeps it.
void Recorder::mark_gap(const Gap& gap) {
  writer_->add_metadata("flisp.gap",
                        {{"topic", gap.topic},
                         {"last_before_ns", std::to_string(gap.last_before_ns)},
                         {"first_after_ns", std::to_string(gap.first_after_ns)},
                         {"silence_s", seconds_text(gap.first_after_ns - gap.last_before_ns)},
                         {"usual_interval_s", seconds_text(gap.usual_interval_ns)},
                         {"expected_missing", std::to_string(gap.expected_missing())},
                         {"resumed", gap.resumed ? "true" : "false"}});
  std::lock_guard<std::mutex> lock(mutex_);
  gaps_.push_back(gap);
  bytes_written_ = earlier_files_bytes_ + writer_->file_bytes();
}

void Recorder::end_old_chunk() {
  if (options_.max_chunk_age_ns <= 0 || writer_->open_chunk_bytes() == 0) return;
  if (std::chrono::steady_clock::now() - chunk_opened_ < std::chrono::nanoseconds(options_.max_chunk_age_ns)) return;
  writer_->end_chunk();
  std::lock_guard<std::mutex> lock(mutex_);
  bytes_written_ = earlier_files_bytes_ + writer_->file_bytes();
}

void Recorder::run() {
  // Wakes at least this often to write chunks that grew old.
  const auto tick = std::chrono::milliseconds(100);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait_for(lock, tick, [this] { return closing_ || !queue_.empty(); });
    if (queue_.empty() && closing_) return;
    std::deque<Queued> batch;
    batch.swap(queue_);
    for (const Queued& q : batch) queued_bytes_ -= q.data.size();
    lock.unlock();
    std::size_t done = 0;
    try {
      for (; done < batch.size(); ++done) {
        if (writer_->open_chunk_bytes() == 0) chunk_opened_ = std::chrono::steady_clock::now();
        write(batch[done]);
      }
      end_old_chunk();
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      // Nothing more can be written: count what is left as dropped.
      for (std::size_t i = done; i < batch.size(); ++i) ++topics_[batch[i].topic].counts.dropped;
      for (const Queued& q : queue_) ++topics_[q.topic].counts.dropped;
      queue_.clear();
      queued_bytes_ = 0;
      closing_ = true;
      return;
    }
    lock.lock();
  }
}

void Recorder::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    closing_ = true;
    wake_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  closing_file_for_good_ = true;
  if (writer_) {
    try {
      close_file();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
  }
  const std::string failure = error();
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace flisp::recording

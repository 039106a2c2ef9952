// The recording side of `flisp record`, without DDS: messages pushed from any
// thread go through a bounded queue (full: the message is dropped and counted,
// the pusher never waits) to a writer thread that writes MCAP files, split by
// size or duration, and stores per-topic counts in each file's Metadata. A
// topic whose arrivals stop and resume gets a "flisp.gap" Metadata record
// (gap_detector.h) as soon as it resumes, and at the close if it is still silent.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/recording/gap_detector.h"
#include "components/recording/mcap_writer.h"
#include "components/recording/message_source.h"

namespace flisp::recording {

struct RecorderOptions {
  /// "run.mcap"; with splitting on, files are run_0.mcap, run_1.mcap, ...
  std::string output_path;
  mcap::McapWriterOptions writer;
  uint64_t split_size_bytes = 0;  ///< 0: no split by size
  int64_t split_duration_ns = 0;  ///< 0: no split by duration (log time since the file's first message)
  uint64_t queue_max_bytes = uint64_t{512} << 20;
  /// An open chunk older than this is written even if not full, which bounds
  /// what a killed recorder loses [ns of wall time; 0: only full chunks].
  int64_t max_chunk_age_ns = 1'000'000'000;
  /// Stored in each file's "flisp.recording" Metadata (command line, domain, ...).
  std::map<std::string, std::string> metadata;
  /// When a topic's silence is a gap (factor 0: none are marked).
  GapOptions gaps;
  /// The clock of the log times pushed [ns]; at close it dates the gaps still
  /// open. Default: the system clock, as `flisp record` stamps messages.
  std::function<int64_t()> now_ns;
};

struct TopicCounts {
  std::string topic;
  uint64_t received = 0;  ///< pushed (written + dropped + still queued)
  uint64_t written = 0;
  uint64_t dropped = 0;   ///< the queue was full
};

class Recorder {
 public:
  /// Opens the first file (throws std::runtime_error when it cannot) and starts the writer thread.
  explicit Recorder(RecorderOptions options);
  /// close(), errors swallowed.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// A new topic (thread-safe); returns its index for push(). Its channel
  /// metadata is stored with the channel (e.g. dds_type_name, QoS).
  std::size_t add_topic(const RecordedTopic& topic, const std::map<std::string, std::string>& channel_metadata);
  /// Queues one message (thread-safe, never waits for the writer).
  void push(std::size_t topic, int64_t log_time_ns, int64_t publish_time_ns, std::vector<uint8_t>&& data);

  std::vector<TopicCounts> counts() const;
  /// Files opened so far, the current one last.
  std::vector<std::string> files() const;
  /// Bytes in the files so far (the open chunk not yet included).
  uint64_t bytes_written() const;
  /// Gaps marked so far, in the order their topics resumed (open ones at close last).
  std::vector<Gap> gaps() const;
  /// The writer thread's failure (disk full, ...), "" while fine.
  std::string error() const;

  /// Writes what is queued, the counts Metadata, and closes the file; rethrows
  /// the writer thread's failure. Pushes after close are dropped.
  void close();

 private:
  struct Topic {
    RecordedTopic topic;
    std::map<std::string, std::string> channel_metadata;
    TopicCounts counts;
    uint64_t written_in_file = 0;
    uint32_t sequence = 0;
  };
  struct Queued {
    std::size_t topic;
    int64_t log_time_ns;
    int64_t publish_time_ns;
    std::vector<uint8_t> data;
  };
  void run();
  void write(const Queued& message);  // writer thread
  void add_new_channels();            // writer thread
  void end_old_chunk();               // writer thread
  void mark_gap(const Gap& gap);      // writer thread
  void open_file();
  void close_file();
  std::string file_name(std::size_t index) const;

  RecorderOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Queued> queue_;
  uint64_t queued_bytes_ = 0;
  bool closing_ = false;
  bool closed_ = false;
  std::string error_;
  std::vector<Topic> topics_;
  std::vector<std::string> files_;
  uint64_t bytes_written_ = 0;
  uint64_t earlier_files_bytes_ = 0;  // of the files already closed
  GapDetector gap_detector_;
  std::vector<Gap> gaps_;
  // Writer thread only:
  std::unique_ptr<mcap::McapWriter> writer_;
  std::map<std::size_t, uint16_t> channel_of_topic_;
  int64_t file_first_time_ns_ = -1;
  bool closing_file_for_good_ = false;  // the last close_file(): open gaps go into it
  std::chrono::steady_clock::time_point chunk_opened_;
  std::thread thread_;
};

}  // namespace flisp::recording

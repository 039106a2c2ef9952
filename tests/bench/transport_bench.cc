#include "tests/bench/transport_bench.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/dds_settings.h"
#include "core/runtime/process.h"
#include "core/type_info.h"
#include "flisp/msg/point_cloud.h"
#include "tests/bench/bench_machine.h"

namespace flisp::bench {

namespace {

namespace dds = eprosima::fastdds::dds;
using core::TimeNs;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------
// Constants of the benchmark.

constexpr std::array<uint32_t, 2> kSizes = {1u << 10, 1u << 20};
constexpr uint64_t kDefaultMessages = 200;
constexpr uint64_t kQuickMessages = 10;
// Rates tried above 20 Hz, in order, until a step is not sustained [Hz].
constexpr std::array<double, 11> kFullLadder_hz = {50,   100,  200,   500,   1000, 2000,
                                                   5000, 1e4,  2e4,   5e4,   1e5};
constexpr std::array<double, 4> kQuickLadder_hz = {100, 1000, 1e4, 1e5};
constexpr double kFullLadderStep_s = 1.5;
constexpr double kQuickLadderStep_s = 0.3;
constexpr uint64_t kFullLadderMinMessages = 50;
constexpr uint64_t kQuickLadderMinMessages = 20;
// A step is sustained when nothing is lost and the sender reached this share of the rate.
constexpr double kMinAchievedFraction = 0.9;
// Between warm-up messages until the first one arrives.
constexpr auto kWarmupPeriod = std::chrono::milliseconds(50);
// Between the warm-up messages that fill every history slot.
constexpr auto kWarmupFillPeriod = std::chrono::milliseconds(10);
constexpr auto kStartTimeout = std::chrono::seconds(30);
constexpr auto kReplyTimeout = std::chrono::seconds(20);
constexpr auto kDrainLimit = std::chrono::seconds(5);
constexpr auto kDrainQuietMin = std::chrono::milliseconds(300);
constexpr auto kQuickDrainQuietMin = std::chrono::milliseconds(150);
// Sleep until this long before a send, then yield-spin: sub-10 us send times.
constexpr TimeNs kSpinWindow_ns = 150'000;
// Payload addresses remembered for the zero-copy check (in flight << this).
constexpr uint32_t kPayloadRing = 1u << 16;
// Records kept by a sink before a take (reserved, so high rates never reallocate).
constexpr std::size_t kRecordReserve = 1u << 18;
constexpr double kMiB = 1024.0 * 1024.0;

// The QoS of the measured port on both sides (and of the raw writer/reader):
// reliable, volatile, `depth` deep (4 by default, as the demo's cloud monitor),
// queued. The components declare the default; the deployment overrides the depth
// and, with --run-inline, makes the framework sinks' input run inline.
core::QoS bench_qos(uint32_t depth, bool run_inline = false) {
  core::QoS qos{core::Reliability::kReliable, core::Durability::kVolatile, depth,
                core::WhenBusy::kQueue};
  qos.run_inline = run_inline;
  return qos;
}
constexpr uint32_t kDefaultDepth = 4;

constexpr const char* kInProcessTopic = "bench/inproc";
constexpr const char* kCloudTopic = "bench/cloud";
constexpr const char* kRawTopic = "bench/raw";

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("interrupted") {}
};

/// CLOCK_MONOTONIC: one clock for every process of the host.
TimeNs steady_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<TimeNs>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

std::string size_label(uint32_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MiB"
                             : std::to_string(bytes >> 10) + " KiB";
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string latency_text(double us) {
  if (us < 1000.0) return format("%.1f µs", us);
  return format("%.2f ms", us / 1000.0);
}

std::string signed_latency_text(double us) {
  return (us < 0 ? "−" : "+") + latency_text(std::fabs(us));
}

std::string rate_text(double hz) {
  if (hz >= 1000.0) return format("%.1f kHz", hz / 1000.0);
  return format("%.1f Hz", hz);
}

// Nearest-rank percentile of sorted values.
template <class T>
double percentile(const std::vector<T>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[std::min(sorted.size(), std::max<std::size_t>(rank, 1)) - 1]);
}

// ---------------------------------------------------------------------------
// Side channel between the bench driver and the bench components of this
// process: the source to publish through, the payload buffers it published,
// and what the sink (or the raw reader) received.

struct Record {
  uint32_t seq = 0;
  int64_t latency_ns = 0;
  bool same_buffer = false;  // the sink saw the payload buffer the source published
};

class BenchSource;

class SideChannel {
 public:
  static SideChannel& get() {
    static SideChannel channel;
    return channel;
  }

  void set_source(BenchSource* source) {
    std::lock_guard<std::mutex> lock(mutex_);
    source_ = source;
  }
  void clear_source(BenchSource* source) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (source_ == source) source_ = nullptr;
  }
  BenchSource* source() {
    std::lock_guard<std::mutex> lock(mutex_);
    return source_;
  }

  void note_published(uint32_t seq, const void* payload) {
    payloads_[seq % kPayloadRing].store(payload, std::memory_order_release);
  }
  bool is_published_buffer(uint32_t seq, const void* payload) const {
    return payload != nullptr &&
           payloads_[seq % kPayloadRing].load(std::memory_order_acquire) == payload;
  }

  void add(const Record& record) {
    std::lock_guard<std::mutex> lock(mutex_);
    records_.push_back(record);
  }
  uint64_t count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_.size();
  }
  std::vector<Record> take() {
    std::vector<Record> fresh;
    fresh.reserve(kRecordReserve);
    std::lock_guard<std::mutex> lock(mutex_);
    fresh.swap(records_);
    return fresh;
  }

 private:
  SideChannel() { records_.reserve(kRecordReserve); }
  std::mutex mutex_;
  BenchSource* source_ = nullptr;
  std::vector<Record> records_;
  std::array<std::atomic<const void*>, kPayloadRing> payloads_{};
};

// ---------------------------------------------------------------------------
// The bench components.

/// bench/transport_source: publishes the clouds the bench driver hands it
/// (from the driver's thread, so the send schedule is exact and the rate can
/// change between steps), stamped with the steady clock.
class BenchSource : public core::Component {
 public:
  explicit BenchSource(core::ComponentContext& context) : Component(context) {
    out_ = declare_output<msg::PointCloud>("cloud", bench_qos(kDefaultDepth));
    SideChannel::get().set_source(this);
  }
  ~BenchSource() override { SideChannel::get().clear_source(this); }

  /// Stamps and publishes `cloud`; returns how long the publish call took [ns].
  /// One caller thread only (Output numbers header.seq without a lock).
  TimeNs publish(msg::PointCloud cloud) {
    SideChannel::get().note_published(next_seq_++, cloud.data().data());
    const TimeNs start = steady_ns();
    cloud.header().stamp(core::to_msg_time(start));
    out_.publish(std::move(cloud));
    return steady_ns() - start;
  }
  uint32_t next_seq() const { return next_seq_; }

 private:
  core::Output<msg::PointCloud> out_;
  uint32_t next_seq_ = 0;  // mirrors the numbering of Output::publish
};

/// bench/transport_sink: records each cloud's latency at handler entry.
class BenchSink : public core::Component {
 public:
  explicit BenchSink(core::ComponentContext& context) : Component(context) {
    declare_input<msg::PointCloud>(
        "cloud",
        [](const core::MessagePtr<msg::PointCloud>& cloud) {
          const TimeNs now = steady_ns();
          SideChannel& side = SideChannel::get();
          const uint32_t seq = cloud->header().seq();
          side.add({seq, now - core::from_msg_time(cloud->header().stamp()),
                    side.is_published_buffer(seq, cloud->data().data())});
        },
        bench_qos(kDefaultDepth));
  }
};

// ---------------------------------------------------------------------------
// The deployment both framework cases load (parent and child parse the same text).

std::string deployment_yaml(uint32_t domain_id, uint32_t depth, bool run_inline) {
  const std::string qos = ", qos: {cloud: {depth: " + std::to_string(depth) + "}}";
  const std::string sink_qos = ", qos: {cloud: {depth: " + std::to_string(depth) +
                               (run_inline ? ", run_inline: true" : "") + "}}";
  return "name: bench_transport\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: inproc\n"
         "    components:\n"
         "      - {name: inproc_source, type: bench/transport_source, remap: {cloud: " +
         kInProcessTopic + "}" + qos + "}\n"
         "      - {name: inproc_sink, type: bench/transport_sink, remap: {cloud: " +
         kInProcessTopic + "}" + sink_qos + "}\n"
         "  - name: source\n"
         "    components:\n"
         "      - {name: source, type: bench/transport_source, remap: {cloud: " + kCloudTopic +
         "}" + qos + "}\n"
         "  - name: sink\n"
         "    components:\n"
         "      - {name: sink, type: bench/transport_sink, remap: {cloud: " + kCloudTopic + "}" +
         sink_qos + "}\n";
}

core::Deployment bench_deployment(uint32_t domain_id, uint32_t depth, bool run_inline) {
  return core::parse_deployment(deployment_yaml(domain_id, depth, run_inline),
                                "bench_transport (built in)");
}

msg::PointCloud make_cloud(uint32_t bytes) {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(1, bytes / 16);
  cloud.header().frame_id("bench");
  auto& data = cloud.data();
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 7 + 3);
  return cloud;
}

// ---------------------------------------------------------------------------
// Raw Fast DDS endpoints with the framework's settings.

class RawParticipant {
 public:
  RawParticipant(uint32_t domain_id, const core::TransportSpec& transport,
                 const std::string& name) {
    const std::string info = core::runtime::participant_user_data("localhost", name, getpid());
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain_id, core::runtime::participant_qos(transport, name, info), nullptr,
        dds::StatusMask::none());
    if (participant_ == nullptr) {
      throw std::runtime_error("raw DDS: cannot create participant '" + name + "' on domain " +
                               std::to_string(domain_id));
    }
    type_ = dds::TypeSupport(core::type_info<msg::PointCloud>().make_type_support());
    if (type_.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("raw DDS: cannot register the PointCloud type");
    }
    topic_ = participant_->create_topic(kRawTopic, type_.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (topic_ == nullptr) throw std::runtime_error("raw DDS: cannot create the topic");
  }
  ~RawParticipant() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

  dds::DomainParticipant* participant() { return participant_; }
  dds::Topic* topic() { return topic_; }

 private:
  dds::DomainParticipant* participant_ = nullptr;
  dds::TypeSupport type_;
  dds::Topic* topic_ = nullptr;
};

class RawWriter {
 public:
  RawWriter(uint32_t domain_id, const core::TransportSpec& transport, const core::QoS& qos)
      : participant_(domain_id, transport, "bench_transport/raw_source") {
    auto* publisher = participant_.participant()->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    // The framework advertises the type's IDL as writer user data; so do we.
    const std::string idl = core::type_info<msg::PointCloud>().idl_text;
    writer_ = publisher == nullptr
                  ? nullptr
                  : publisher->create_datawriter(
                        participant_.topic(),
                        core::runtime::writer_qos(qos,
                                                  std::vector<uint8_t>(idl.begin(), idl.end())),
                        nullptr, dds::StatusMask::none());
    if (writer_ == nullptr) throw std::runtime_error("raw DDS: cannot create the writer");
  }
  void wait_matched(const std::function<bool()>& cancelled) {
    const auto deadline = Clock::now() + kStartTimeout;
    dds::PublicationMatchedStatus status;
    while (writer_->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
           status.current_count == 0) {
      if (Clock::now() > deadline) {
        throw std::runtime_error("raw DDS: the child's reader did not match within 30 s");
      }
      if (cancelled && cancelled()) throw Cancelled();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  dds::DataWriter* writer() { return writer_; }

 private:
  RawParticipant participant_;
  dds::DataWriter* writer_ = nullptr;
};

// Takes every sample into one reused message (the usual raw pattern) and
// records its latency right after take.
class RawListener : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const TimeNs now = steady_ns();
      SideChannel::get().add(
          {sample_.header().seq(), now - core::from_msg_time(sample_.header().stamp()), false});
    }
  }

 private:
  msg::PointCloud sample_;
};

class RawReader {
 public:
  RawReader(uint32_t domain_id, const core::TransportSpec& transport, const core::QoS& qos)
      : participant_(domain_id, transport, "bench_transport/raw_sink") {
    auto* subscriber = participant_.participant()->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    reader_ = subscriber == nullptr
                  ? nullptr
                  : subscriber->create_datareader(participant_.topic(),
                                                  core::runtime::reader_qos(qos), &listener_,
                                                  dds::StatusMask::data_available());
    if (reader_ == nullptr) throw std::runtime_error("raw DDS: cannot create the reader");
  }
  ~RawReader() { reader_->set_listener(nullptr); }

 private:
  RawListener listener_;  // outlives the reader (declared before the participant is deleted)
  RawParticipant participant_;
  dds::DataReader* reader_ = nullptr;
};

// ---------------------------------------------------------------------------
// Senders: prepare a message (untimed), then send it at its due time.

class Sender {
 public:
  virtual ~Sender() = default;
  virtual void prepare(const msg::PointCloud& cloud) = 0;
  /// Stamps and sends the prepared message; returns the send call's duration [ns].
  virtual TimeNs send() = 0;
  virtual uint32_t next_seq() const = 0;
};

class FrameworkSender : public Sender {
 public:
  FrameworkSender() : source_(SideChannel::get().source()) {
    if (source_ == nullptr) throw std::logic_error("bench: no bench/transport_source loaded");
  }
  // Messages are shared and immutable once published: each needs its own copy.
  void prepare(const msg::PointCloud& cloud) override { pending_ = cloud; }
  TimeNs send() override { return source_->publish(std::move(pending_)); }
  uint32_t next_seq() const override { return source_->next_seq(); }

 private:
  BenchSource* source_;
  msg::PointCloud pending_;
};

class RawSender : public Sender {
 public:
  explicit RawSender(RawWriter& writer) : writer_(writer) {}
  // Each message's payload is written anew, as a driver would, into one reused
  // message (the writer serialises on write); the framework's sender also
  // allocates it, because published messages are shared and immutable.
  void prepare(const msg::PointCloud& cloud) override { message_ = cloud; }
  TimeNs send() override {
    message_.header().seq(next_seq_++);
    const TimeNs start = steady_ns();
    message_.header().stamp(core::to_msg_time(start));
    writer_.writer()->write(&message_);
    return steady_ns() - start;
  }
  uint32_t next_seq() const override { return next_seq_; }

 private:
  RawWriter& writer_;
  msg::PointCloud message_;
  uint32_t next_seq_ = 0;
};

// ---------------------------------------------------------------------------
// Sinks: where the received records are read.

class Sink {
 public:
  virtual ~Sink() = default;
  /// Records received and not yet taken.
  virtual uint64_t count() = 0;
  virtual std::vector<Record> take() = 0;
};

class LocalSink : public Sink {
 public:
  uint64_t count() override { return SideChannel::get().count(); }
  std::vector<Record> take() override { return SideChannel::get().take(); }
};

/// The floor of any delivery to another thread, without the framework: a
/// stamp queued under a mutex and a condition_variable notify to a thread
/// that sleeps between messages, as Executor::post_message does.
class BareHandoff : public Sender, public Sink {
 public:
  BareHandoff() : consumer_([this] { consume(); }) {}
  ~BareHandoff() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    consumer_.join();
  }
  BareHandoff(const BareHandoff&) = delete;
  BareHandoff& operator=(const BareHandoff&) = delete;

  void prepare(const msg::PointCloud&) override {}
  TimeNs send() override {
    const TimeNs start = steady_ns();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back({next_seq_++, start, false});
    }
    wake_.notify_one();
    return steady_ns() - start;
  }
  uint32_t next_seq() const override { return next_seq_; }
  uint64_t count() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_.size();
  }
  std::vector<Record> take() override {
    std::vector<Record> taken;
    std::lock_guard<std::mutex> lock(mutex_);
    taken.swap(records_);
    return taken;
  }

 private:
  void consume() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return done_ || !queue_.empty(); });
      if (done_) return;
      const TimeNs now = steady_ns();
      for (const Record& sent : queue_) records_.push_back({sent.seq, now - sent.latency_ns, false});
      queue_.clear();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Record> queue_;  // latency_ns holds the send time until consumed
  std::vector<Record> records_;
  bool done_ = false;
  uint32_t next_seq_ = 0;
  std::thread consumer_;  // last: starts once the members above exist
};

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Lines from a file descriptor, with a deadline.
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  enum class Result { kLine, kTimeout, kEnd };
  Result read_line(std::string& line, Clock::time_point deadline) {
    while (true) {
      const std::size_t newline = buffer_.find('\n');
      if (newline != std::string::npos) {
        line.assign(buffer_, 0, newline);
        buffer_.erase(0, newline + 1);
        return Result::kLine;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return Result::kTimeout;
      pollfd fds{fd_, POLLIN, 0};
      const int ready = poll(&fds, 1, static_cast<int>(std::min<int64_t>(left.count(), 1000)));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;
      char chunk[1 << 16];
      const ssize_t n = read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return Result::kEnd;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

/// A sink role of this program in a child process, driven through its stdin
/// and stdout. Its stderr is ours (its log lines show up in the output).
class ChildSink : public Sink {
 public:
  ChildSink(std::vector<std::string> argv, std::string what) : what_(std::move(what)) {
    int to_child[2];
    int from_child[2];
    if (pipe2(to_child, O_CLOEXEC) != 0) throw std::runtime_error("bench: pipe failed");
    if (pipe2(from_child, O_CLOEXEC) != 0) {
      close(to_child[0]);
      close(to_child[1]);
      throw std::runtime_error("bench: pipe failed");
    }
    std::vector<char*> c_argv;
    for (auto& arg : argv) c_argv.push_back(arg.data());
    c_argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      dup2(to_child[0], STDIN_FILENO);
      dup2(from_child[1], STDOUT_FILENO);
      execv(c_argv[0], c_argv.data());
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    if (pid_ < 0) {
      close(to_child[1]);
      close(from_child[0]);
      throw std::runtime_error("bench: fork failed");
    }
    in_fd_ = to_child[1];
    out_fd_ = from_child[0];
    reader_ = std::make_unique<LineReader>(out_fd_);
  }

  ~ChildSink() override {
    try {
      quit();
    } catch (const std::exception& error) {
      std::cerr << "bench: " << what_ << ": " << error.what() << "\n";
    }
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (in_fd_ >= 0) close(in_fd_);
    if (out_fd_ >= 0) close(out_fd_);
  }
  ChildSink(const ChildSink&) = delete;
  ChildSink& operator=(const ChildSink&) = delete;

  void wait_ready() { expect("@ready", kStartTimeout); }

  uint64_t count() override {
    command("count");
    return std::strtoull(expect("@count ", kReplyTimeout).c_str() + 7, nullptr, 10);
  }

  std::vector<Record> take() override {
    command("take");
    std::vector<Record> records;
    const auto deadline = Clock::now() + kReplyTimeout;
    while (true) {
      const std::string line = next_protocol_line(deadline);
      if (line.rfind("@rec ", 0) == 0) {
        char* end = nullptr;
        Record record;
        record.seq = static_cast<uint32_t>(std::strtoul(line.c_str() + 5, &end, 10));
        record.latency_ns = std::strtoll(end, &end, 10);
        record.same_buffer = std::strtol(end, &end, 10) != 0;
        records.push_back(record);
      } else if (line.rfind("@end ", 0) == 0) {
        const auto expected = std::strtoull(line.c_str() + 5, nullptr, 10);
        if (expected != records.size()) {
          throw std::runtime_error("bench: " + what_ + " sent " + std::to_string(records.size()) +
                                   " records but announced " + std::to_string(expected));
        }
        return records;
      } else {
        throw std::runtime_error("bench: unexpected answer from " + what_ + ": " + line);
      }
    }
  }

  /// Asks the child to stop and reaps it; returns its exit status (-1 if killed).
  int quit() {
    if (pid_ <= 0 || exited_) return status_;
    if (write_all(in_fd_, "quit\n")) {
      try {
        expect("@bye", kReplyTimeout);
      } catch (const std::exception&) {
        // reaped (or killed) below
      }
    }
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < deadline) {
      int raw_status = 0;
      if (waitpid(pid_, &raw_status, WNOHANG) == pid_) {
        exited_ = true;
        status_ = WIFEXITED(raw_status) ? WEXITSTATUS(raw_status) : -1;
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    exited_ = true;
    status_ = -1;
    return status_;
  }

 private:
  void command(const std::string& text) {
    if (!write_all(in_fd_, text + "\n")) {
      throw std::runtime_error("bench: " + what_ + " is gone (cannot write to its stdin)");
    }
  }

  // The next line starting with '@'; other lines (Fast DDS log output on
  // stdout) are passed on to stderr.
  std::string next_protocol_line(Clock::time_point deadline) {
    std::string line;
    while (true) {
      const auto result = reader_->read_line(line, deadline);
      if (result == LineReader::Result::kTimeout) {
        throw std::runtime_error("bench: " + what_ + " did not answer in time");
      }
      if (result == LineReader::Result::kEnd) {
        throw std::runtime_error("bench: " + what_ + " exited unexpectedly");
      }
      if (!line.empty() && line[0] == '@') return line;
      std::cerr << "[" << what_ << "] " << line << "\n";
    }
  }

  std::string expect(const std::string& prefix, std::chrono::seconds timeout) {
    const std::string line = next_protocol_line(Clock::now() + timeout);
    if (line.rfind(prefix, 0) != 0) {
      throw std::runtime_error("bench: " + what_ + " answered '" + line + "', expected '" +
                               prefix + "...'");
    }
    return line;
  }

  std::string what_;
  pid_t pid_ = -1;
  int in_fd_ = -1;
  int out_fd_ = -1;
  bool exited_ = false;
  int status_ = -1;
  std::unique_ptr<LineReader> reader_;
};

// ---------------------------------------------------------------------------
// Steps.

struct Plan {
  uint64_t messages = kDefaultMessages;
  std::vector<double> ladder_hz;
  double ladder_step_s = kFullLadderStep_s;
  uint64_t ladder_min_messages = kFullLadderMinMessages;
  bool retry_failed_step = true;  // run a failed ladder step once more (not in quick runs)
  Clock::duration drain_quiet = kDrainQuietMin;
  // Messages sent after the first arrives, at a new size: enough to use every
  // writer and reader history slot once (PREALLOCATED_WITH_REALLOC grows each
  // slot on its first larger sample: at depth 64 that made 1 MiB samples take
  // 4-5 ms until all slots had grown).
  uint32_t warmup_messages = 0;
  std::function<bool()> cancelled;

  void check_cancelled() const {
    if (cancelled && cancelled()) throw Cancelled();
  }
};

void wait_until_ns(TimeNs due) {
  while (true) {
    const TimeNs left = due - steady_ns();
    if (left <= 0) return;
    if (left > kSpinWindow_ns) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(left - kSpinWindow_ns / 2));
    } else {
      std::this_thread::yield();
    }
  }
}

// Waits until `expected` records are in the sink, or nothing arrived for a while.
void drain(Sink& sink, uint64_t expected, TimeNs period_ns, Clock::duration quiet_min) {
  const auto quiet = std::max<Clock::duration>(
      quiet_min, std::chrono::nanoseconds(std::min<TimeNs>(5 * period_ns, 2'000'000'000)));
  const auto give_up = Clock::now() + kDrainLimit;
  uint64_t seen = sink.count();
  auto last_change = Clock::now();
  while (seen < expected) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const uint64_t now_seen = sink.count();
    const auto now = Clock::now();
    if (now_seen != seen) {
      seen = now_seen;
      last_change = now;
    }
    if (now - last_change > quiet || now > give_up) break;
  }
}

TransportStep run_step(const std::string& case_id, Sender& sender, Sink& sink,
                       const msg::PointCloud& cloud, const std::string& label, double rate_hz,
                       uint64_t count, const Plan& plan) {
  TransportStep step;
  step.case_id = case_id;
  step.bytes = static_cast<uint32_t>(cloud.data().size());
  step.label = label;
  step.target_hz = rate_hz;
  step.sent = count;

  const auto period_ns = static_cast<TimeNs>(std::llround(1e9 / rate_hz));
  const uint32_t first_seq = sender.next_seq();
  std::vector<TimeNs> call_ns;
  call_ns.reserve(count);
  sender.prepare(cloud);
  const TimeNs start = steady_ns() + 1'000'000;
  TimeNs first_send = 0;
  TimeNs last_send = 0;
  for (uint64_t i = 0; i < count; ++i) {
    wait_until_ns(start + static_cast<TimeNs>(i) * period_ns);
    const TimeNs now = steady_ns();
    if (i == 0) first_send = now;
    last_send = now;
    call_ns.push_back(sender.send());
    if (i + 1 < count) sender.prepare(cloud);
    if ((i & 255) == 0) plan.check_cancelled();
  }
  drain(sink, count, period_ns, plan.drain_quiet);
  const std::vector<Record> records = sink.take();

  std::vector<char> seen(count, 0);
  std::vector<int64_t> latencies;
  latencies.reserve(count);
  for (const Record& record : records) {
    const uint32_t offset = record.seq - first_seq;  // modulo 2^32
    if (offset >= count || seen[offset]) continue;
    seen[offset] = 1;
    latencies.push_back(record.latency_ns);
    if (record.same_buffer) ++step.same_buffer;
  }
  std::sort(latencies.begin(), latencies.end());
  std::sort(call_ns.begin(), call_ns.end());
  step.received = latencies.size();
  step.lost = count - step.received;
  step.p50_us = percentile(latencies, 0.50) / 1e3;
  step.p99_us = percentile(latencies, 0.99) / 1e3;
  step.max_us = latencies.empty() ? 0.0 : static_cast<double>(latencies.back()) / 1e3;
  step.achieved_hz = count > 1 && last_send > first_send
                         ? static_cast<double>(count - 1) * 1e9 /
                               static_cast<double>(last_send - first_send)
                         : rate_hz;
  step.mib_per_s = step.achieved_hz * static_cast<double>(step.bytes) *
                   static_cast<double>(step.received) / static_cast<double>(count) / kMiB;
  step.send_call_p50_us = percentile(call_ns, 0.50) / 1e3;
  step.sustainable = step.lost == 0 && step.achieved_hz >= kMinAchievedFraction * rate_hz;
  return step;
}

std::string case_title(const std::string& case_id) {
  if (case_id == "in_process") return "in-process, component → component";
  if (case_id == "bare_handoff") return "bare thread hand-off, no framework";
  if (case_id == "framework") return "2 processes, framework";
  return "2 processes, raw Fast DDS";
}

void print_step(std::ostream& out, const TransportStep& s, const std::string& note = "") {
  out << "  " << case_title(s.case_id) << ", " << size_label(s.bytes) << ", " << s.label
      << ": sent " << s.sent << " received " << s.received << " lost " << s.lost << " | p50 "
      << latency_text(s.p50_us) << " p99 " << latency_text(s.p99_us) << " max "
      << latency_text(s.max_us) << " | " << rate_text(s.achieved_hz) << " "
      << format("%.2f", s.mib_per_s) << " MiB/s | send call p50 " << latency_text(s.send_call_p50_us)
      << (s.sustainable ? " | sustained" : " | NOT sustained") << note << "\n";
  out.flush();
}

// Sends until the sink has received one message (discovery), then enough more
// to use every history slot at this size; discards what arrived.
void warm_up(Sender& sender, Sink& sink, const msg::PointCloud& cloud, const Plan& plan) {
  const auto deadline = Clock::now() + kStartTimeout;
  while (sink.count() == 0) {
    if (Clock::now() > deadline) {
      throw std::runtime_error("bench: no message reached the sink within 30 s (discovery?)");
    }
    plan.check_cancelled();
    sender.prepare(cloud);
    sender.send();
    std::this_thread::sleep_for(kWarmupPeriod);
  }
  for (uint32_t i = 0; i < plan.warmup_messages; ++i) {
    sender.prepare(cloud);
    sender.send();
    std::this_thread::sleep_for(kWarmupFillPeriod);
  }
  drain(sink, static_cast<uint64_t>(plan.warmup_messages) + 1, 0, plan.drain_quiet);
  sink.take();
}

// One case of an interleaved group: its sender, its sink and how far it got.
struct CaseRun {
  std::string case_id;
  Sender* sender = nullptr;
  Sink* sink = nullptr;
  bool in_table = true;     // rows in the Markdown table (else sweep/JSON only)
  bool ladder = true;       // climbs the rate ladder after 20 Hz
  // Per size, reset for each:
  bool climbing = false;
  bool all_passed = false;
  TransportStep best;
  std::vector<TransportStep> rows;
};

// Runs a group of cases for every size: 10 Hz, 20 Hz, then the ladder, one
// step of each case after the other (alternating which goes first), so that
// the cases compared see the same machine load.
void run_group(std::vector<CaseRun>& cases, const Plan& plan, TransportBenchReport& report,
               std::ostream& out) {
  std::size_t turn = 0;
  // Runs `step_of` for each selected case in alternating order.
  auto each_case = [&](const std::function<bool(const CaseRun&)>& selected,
                       const std::function<void(CaseRun&)>& step_of) {
    std::vector<CaseRun*> order;
    for (CaseRun& c : cases) {
      if (selected(c)) order.push_back(&c);
    }
    if (turn++ % 2 == 1) std::reverse(order.begin(), order.end());
    for (CaseRun* c : order) step_of(*c);
  };
  const auto all = [](const CaseRun&) { return true; };

  for (const uint32_t bytes : kSizes) {
    const msg::PointCloud cloud = make_cloud(bytes);
    for (CaseRun& c : cases) warm_up(*c.sender, *c.sink, cloud, plan);
    for (const double rate : {10.0, 20.0}) {
      each_case(all, [&](CaseRun& c) {
        const TransportStep step = run_step(c.case_id, *c.sender, *c.sink, cloud,
                                            rate == 10.0 ? "10 Hz" : "20 Hz", rate, plan.messages,
                                            plan);
        print_step(out, step);
        report.sweep.push_back(step);
        c.rows.push_back(step);
        if (rate == 10.0) {
          c.best = step;
          c.all_passed = false;
        } else {
          if (step.sustainable || !c.best.sustainable) c.best = step;
          c.climbing = c.ladder && step.sustainable;
          c.all_passed = step.sustainable;
        }
      });
    }
    for (const double rate : plan.ladder_hz) {
      const auto count = std::max<uint64_t>(plan.ladder_min_messages,
                                            static_cast<uint64_t>(rate * plan.ladder_step_s));
      each_case([](const CaseRun& c) { return c.climbing; }, [&](CaseRun& c) {
        TransportStep step = run_step(c.case_id, *c.sender, *c.sink, cloud, rate_text(rate), rate,
                                      count, plan);
        report.sweep.push_back(step);
        if (!step.sustainable && plan.retry_failed_step) {
          print_step(out, step, " (retrying once)");
          step = run_step(c.case_id, *c.sender, *c.sink, cloud, rate_text(rate), rate, count, plan);
          report.sweep.push_back(step);
        }
        print_step(out, step);
        if (step.sustainable) {
          c.best = step;
        } else {
          c.climbing = false;
          c.all_passed = false;
        }
      });
    }
    for (CaseRun& c : cases) {
      if (!c.ladder) continue;
      TransportStep max_row = c.best;
      max_row.label = "max";
      max_row.ladder_cap = c.all_passed;
      c.rows.push_back(max_row);
    }
  }
  for (CaseRun& c : cases) {
    if (!c.in_table) continue;
    report.table.insert(report.table.end(), c.rows.begin(), c.rows.end());
  }
}

// ---------------------------------------------------------------------------
// Overhead measurements outside the cases.

// Deserialising into a fresh message (what the framework's reader does per
// sample) versus into a reused one (what a raw reader may do).
std::vector<std::string> deserialisation_findings(uint64_t repetitions) {
  std::vector<std::string> lines;
  const core::TypeInfo& type = core::type_info<msg::PointCloud>();
  std::unique_ptr<dds::TopicDataType> support(type.make_type_support());
  for (const uint32_t bytes : kSizes) {
    msg::PointCloud cloud = make_cloud(bytes);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(
        support->getSerializedSizeProvider(&cloud)());
    std::vector<TimeNs> serialise;
    std::vector<TimeNs> fresh;
    std::vector<TimeNs> reused;
    std::vector<TimeNs> deleting;
    msg::PointCloud target;
    for (uint64_t i = 0; i < repetitions; ++i) {
      payload.length = 0;
      payload.pos = 0;
      TimeNs t0 = steady_ns();
      support->serialize(&cloud, &payload);
      serialise.push_back(steady_ns() - t0);

      payload.pos = 0;
      t0 = steady_ns();
      void* data = type.create_data();
      support->deserialize(&payload, data);
      fresh.push_back(steady_ns() - t0);
      t0 = steady_ns();
      type.delete_data(data);
      deleting.push_back(steady_ns() - t0);

      payload.pos = 0;
      t0 = steady_ns();
      support->deserialize(&payload, &target);
      reused.push_back(steady_ns() - t0);
    }
    for (auto* v : {&serialise, &fresh, &reused, &deleting}) std::sort(v->begin(), v->end());
    lines.push_back(
        "CDR, " + size_label(bytes) + " cloud (p50 of " + std::to_string(repetitions) +
        "): serialise " + latency_text(percentile(serialise, 0.5) / 1e3) +
        "; deserialise into a new message (create_data) " +
        latency_text(percentile(fresh, 0.5) / 1e3) + " vs into a reused message " +
        latency_text(percentile(reused, 0.5) / 1e3) + " (fastcdr resize() zero-fills a new " +
        "vector before copying; DdsDomain's Reader reuses the messages its handlers let go of, "
        "message_pool.h); delete " + latency_text(percentile(deleting, 0.5) / 1e3));
  }
  return lines;
}

// ---------------------------------------------------------------------------
// Report.

const TransportStep* find_row(const TransportBenchReport& report, const std::string& case_id,
                              uint32_t bytes, const std::string& label) {
  for (const TransportStep& s : report.table) {
    if (s.case_id == case_id && s.bytes == bytes && s.label == label) return &s;
  }
  return nullptr;
}

void add_targets(TransportBenchReport& report) {
  const uint32_t mib = 1u << 20;
  auto latency_target = [&](const std::string& name, const std::string& case_id,
                            const std::string& label, bool p99, double limit_us) {
    const TransportStep* s = find_row(report, case_id, mib, label);
    if (s == nullptr) return;
    const double value = p99 ? s->p99_us : s->p50_us;
    report.targets.push_back({name, latency_text(value) + " (" + std::to_string(s->received) +
                                        " of " + std::to_string(s->sent) + " received)",
                              s->received > 0 && s->lost == 0 && value <= limit_us});
  };
  latency_target("in-process 1 MiB latency p50 ≤ 20 µs (10 Hz)", "in_process", "10 Hz", false, 20.0);
  latency_target("in-process 1 MiB latency p99 ≤ 20 µs (10 Hz; the brief names no percentile)",
                 "in_process", "10 Hz", true, 20.0);
  uint64_t received = 0;
  uint64_t same = 0;
  for (const TransportStep& s : report.sweep) {
    if (s.case_id != "in_process") continue;
    received += s.received;
    same += s.same_buffer;
  }
  report.targets.push_back({"in-process zero-copy: the sink got the published payload buffer",
                            std::to_string(same) + " of " + std::to_string(received) +
                                " messages (same address)",
                            received > 0 && same == received});
  latency_target("2 processes (framework) 1 MiB p50 ≤ 0.5 ms (10 Hz)", "framework", "10 Hz", false,
                 500.0);
  latency_target("2 processes (framework) 1 MiB p99 ≤ 2 ms (10 Hz)", "framework", "10 Hz", true,
                 2000.0);
  if (const TransportStep* s = find_row(report, "framework", mib, "20 Hz")) {
    report.targets.push_back({"2 processes (framework) 1 MiB no loss at 20 Hz",
                              std::to_string(s->lost) + " lost of " + std::to_string(s->sent),
                              s->sent > 0 && s->lost == 0});
  }
}

std::string ratio_text(double framework, double raw) {
  return raw > 0.0 ? format("%.2f", framework / raw) : "n/a";
}

std::string json_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(c));
      out += code;
    } else {
      out += c;
    }
  }
  return out;
}

struct RunInfo {
  std::string date_utc;
  std::string machine;
  std::string load_start;
  std::string load_end;
};

void write_json(const std::string& path, const TransportBenchReport& report, const RunInfo& info,
                const Plan& plan, const TransportBenchOptions& options) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("bench: cannot write JSON file '" + path + "'");
  auto step_json = [](const TransportStep& s) {
    std::ostringstream o;
    o << "{\"case\": \"" << s.case_id << "\", \"bytes\": " << s.bytes << ", \"label\": \""
      << json_escape(s.label) << "\", \"target_hz\": " << s.target_hz << ", \"sent\": " << s.sent
      << ", \"received\": " << s.received << ", \"lost\": " << s.lost << ", \"p50_us\": " << s.p50_us
      << ", \"p99_us\": " << s.p99_us << ", \"max_us\": " << s.max_us
      << ", \"achieved_hz\": " << s.achieved_hz << ", \"mib_per_s\": " << s.mib_per_s
      << ", \"send_call_p50_us\": " << s.send_call_p50_us << ", \"same_buffer\": " << s.same_buffer
      << ", \"sustainable\": " << (s.sustainable ? "true" : "false")
      << ", \"ladder_cap\": " << (s.ladder_cap ? "true" : "false") << "}";
    return o.str();
  };
  out << "{\n  \"benchmark\": \"flisp bench transport\",\n  \"date\": \"" << info.date_utc
      << "\",\n  \"machine\": \"" << json_escape(info.machine) << "\",\n  \"load_average_start\": \""
      << json_escape(info.load_start) << "\",\n  \"load_average_end\": \""
      << json_escape(info.load_end) << "\",\n  \"quick\": " << (options.quick ? "true" : "false")
      << ",\n  \"messages_per_fixed_step\": " << plan.messages
      << ",\n  \"domain_id\": " << options.domain_id << ",\n  \"qos\": \""
      << json_escape(core::to_string(bench_qos(options.depth, options.run_inline)))
      << "\",\n  \"run_inline\": " << (options.run_inline ? "true" : "false")
      << ",\n  \"table\": [\n";
  for (std::size_t i = 0; i < report.table.size(); ++i) {
    out << "    " << step_json(report.table[i]) << (i + 1 < report.table.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"sweep\": [\n";
  for (std::size_t i = 0; i < report.sweep.size(); ++i) {
    out << "    " << step_json(report.sweep[i]) << (i + 1 < report.sweep.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"targets\": [\n";
  for (std::size_t i = 0; i < report.targets.size(); ++i) {
    const TargetCheck& t = report.targets[i];
    out << "    {\"name\": \"" << json_escape(t.name) << "\", \"measured\": \""
        << json_escape(t.measured) << "\", \"pass\": " << (t.pass ? "true" : "false") << "}"
        << (i + 1 < report.targets.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"findings\": [\n";
  for (std::size_t i = 0; i < report.findings.size(); ++i) {
    out << "    \"" << json_escape(report.findings[i]) << "\""
        << (i + 1 < report.findings.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  if (!out) throw std::runtime_error("bench: writing JSON file '" + path + "' failed");
}

// Removes leftovers of the benchmark's participants, whatever happens.
class ShmCleanup {
 public:
  ~ShmCleanup() { clean(); }
  int clean() {
    if (done_) return status_;
    done_ = true;
    status_ = std::system("fastdds shm clean > /dev/null 2>&1");
    return status_;
  }

 private:
  bool done_ = false;
  int status_ = 0;
};

// Writes to a child whose read end is closed must fail, not kill us.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &previous_);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }

 private:
  struct sigaction previous_ {};
};

}  // namespace

std::string TransportBenchOptions::validate() const {
  if (domain_id > 232) {
    return "domain_id " + std::to_string(domain_id) +
           " is out of range: Fast DDS ports need 0..232 (--domain N)";
  }
  if (messages == 1 || messages > 1'000'000) {
    return "messages " + std::to_string(messages) +
           " is out of range: use 2..1000000 messages per fixed-rate step (--messages N)";
  }
  if (depth == 0 || depth > 1000) {
    return "depth " + std::to_string(depth) + " is out of range: use 1..1000 (--depth N)";
  }
  if (self_command.empty()) {
    return "self_command is empty: the child sink roles need the program to re-execute";
  }
  return "";
}

std::string markdown_table(const TransportBenchReport& report) {
  std::ostringstream out;
  out << "| case | size | rate | sent | received | lost | p50 | p99 | max | achieved rate | MiB/s |\n"
         "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const TransportStep& s : report.table) {
    std::string rate = s.label;
    if (s.label == "max") {
      rate = s.sustainable ? (s.ladder_cap ? "max (≥ ladder top)" : "max sustained")
                           : "max: none sustained";
    }
    out << "| " << case_title(s.case_id) << " | " << size_label(s.bytes) << " | " << rate << " | "
        << s.sent << " | " << s.received << " | " << s.lost << " | " << latency_text(s.p50_us)
        << " | " << latency_text(s.p99_us) << " | " << latency_text(s.max_us) << " | "
        << rate_text(s.achieved_hz) << " | " << format("%.2f", s.mib_per_s) << " |\n";
  }
  return out.str();
}

TransportBenchReport run_transport_bench(const TransportBenchOptions& options, std::ostream& out) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("bench transport: " + problem);

  Plan plan;
  plan.messages = options.messages != 0 ? options.messages
                                        : (options.quick ? kQuickMessages : kDefaultMessages);
  if (options.quick) {
    plan.ladder_hz.assign(kQuickLadder_hz.begin(), kQuickLadder_hz.end());
    plan.ladder_step_s = kQuickLadderStep_s;
    plan.ladder_min_messages = kQuickLadderMinMessages;
    plan.retry_failed_step = false;
    plan.drain_quiet = kQuickDrainQuietMin;
  } else {
    plan.ladder_hz.assign(kFullLadder_hz.begin(), kFullLadder_hz.end());
  }
  plan.cancelled = options.cancelled;
  plan.warmup_messages = options.depth +
                         static_cast<uint32_t>(std::max(core::runtime::kReaderExtraSamples,
                                                        core::runtime::kWriterExtraSamples));

  IgnoreSigpipe ignore_sigpipe;
  ShmCleanup shm_cleanup;
  RunInfo info{utc_now(), machine_text(), read_first_line("/proc/loadavg"), ""};
  const core::Deployment deployment =
      bench_deployment(options.domain_id, options.depth, options.run_inline);
  const core::QoS qos = bench_qos(options.depth);

  out << "# flisp bench transport\n\n"
      << "date " << info.date_utc << "; machine: " << info.machine << "; load average "
      << info.load_start << "\n"
      << "flisp::msg::PointCloud, data of 1 KiB and 1 MiB; port QoS " << core::to_string(qos)
      << (options.run_inline ? "; the framework sinks' input run_inline (handler on the "
                               "delivering thread when idle)"
                             : "; the framework sinks' handler on its component's thread")
      << "; DDS domain " << options.domain_id << "; transport: shared memory "
      << (deployment.transport.shm_segment_bytes >> 20) << " MiB segment + UDP on 127.0.0.1\n"
      << plan.messages << " messages at 10 Hz and at 20 Hz, then a rate ladder ("
      << (options.quick ? "quick" : "full") << ") until a step loses messages or the sender "
      << "reaches < " << static_cast<int>(kMinAchievedFraction * 100) << "% of the rate.\n"
      << "latency = sink handler entry − publish call, both CLOCK_MONOTONIC.\n";
  out.flush();

  TransportBenchReport report;
  auto child_argv = [&](const std::string& role) {
    std::vector<std::string> argv = options.self_command;
    argv.insert(argv.end(), {"--role", role, "--domain", std::to_string(options.domain_id),
                             "--depth", std::to_string(options.depth)});
    if (options.run_inline) argv.emplace_back("--run-inline");
    return argv;
  };

  // 1. In one process, interleaved with the bare thread hand-off (its floor).
  {
    core::runtime::Process process(deployment, "inproc");
    process.start();
    FrameworkSender sender;
    LocalSink sink;
    BareHandoff handoff;
    std::vector<CaseRun> cases(2);
    cases[0].case_id = "in_process";
    cases[0].sender = &sender;
    cases[0].sink = &sink;
    cases[1].case_id = "bare_handoff";
    cases[1].sender = &handoff;
    cases[1].sink = &handoff;
    cases[1].in_table = false;
    cases[1].ladder = false;
    out << "\nin one process (with a bare thread hand-off as reference)\n";
    run_group(cases, plan, report, out);
    process.stop();
  }
  SideChannel::get().take();

  // 2 and 3. Two processes: the framework and raw Fast DDS with the
  // framework's settings, both children running, steps interleaved.
  {
    ChildSink framework_child(child_argv("sink"), "framework sink child");
    ChildSink raw_child(child_argv("raw-sink"), "raw DDS sink child");
    framework_child.wait_ready();
    raw_child.wait_ready();
    core::runtime::Process process(deployment, "source");
    process.start();
    FrameworkSender framework_sender;
    RawWriter writer(options.domain_id, deployment.transport, qos);
    writer.wait_matched(plan.cancelled);
    RawSender raw_sender(writer);
    std::vector<CaseRun> cases(2);
    cases[0].case_id = "framework";
    cases[0].sender = &framework_sender;
    cases[0].sink = &framework_child;
    cases[1].case_id = "raw_dds";
    cases[1].sender = &raw_sender;
    cases[1].sink = &raw_child;
    out << "\nbetween two processes (framework and raw Fast DDS, steps interleaved)\n";
    run_group(cases, plan, report, out);
    process.stop();
    if (framework_child.quit() != 0) {
      throw std::runtime_error("bench: the framework sink child failed");
    }
    if (raw_child.quit() != 0) throw std::runtime_error("bench: the raw DDS sink child failed");
  }

  // Overhead analysis.
  const uint32_t kib = kSizes[0];
  const uint32_t mib = kSizes[1];
  for (const uint32_t bytes : kSizes) {
    const TransportStep* fw = find_row(report, "framework", bytes, "10 Hz");
    const TransportStep* raw = find_row(report, "raw_dds", bytes, "10 Hz");
    if (fw == nullptr || raw == nullptr) continue;
    report.findings.push_back(
        "send call, " + size_label(bytes) + " at 10 Hz (p50): framework Output::publish " +
        latency_text(fw->send_call_p50_us) + " vs raw DataWriter::write " +
        latency_text(raw->send_call_p50_us) + " (both serialise and hand the sample to shared memory)");
    report.findings.push_back(
        "one-way latency, " + size_label(bytes) + " at 10 Hz (p50): framework " +
        latency_text(fw->p50_us) + " vs raw " + latency_text(raw->p50_us) + ": framework − raw = " +
        signed_latency_text(fw->p50_us - raw->p50_us) + " p50, " +
        signed_latency_text(fw->p99_us - raw->p99_us) + " p99 (p99 of " +
        std::to_string(fw->received) + " samples is noisy here)");
  }
  if (const TransportStep* inproc = find_row(report, "in_process", kib, "10 Hz")) {
    report.findings.push_back(
        options.run_inline
            ? "run_inline: in-process 1 KiB p50 " + latency_text(inproc->p50_us) +
                  " is the publish path up to the handler, on the publisher's thread (no "
                  "wake-up); between processes the sink's handler runs on the DDS listener "
                  "thread, as raw code does"
            : "thread hand-off: in-process 1 KiB p50 " + latency_text(inproc->p50_us) +
                  " is almost only Executor::post_message → executor thread wake-up; between "
                  "processes the framework pays it once more (DDS listener thread → sink "
                  "executor), raw code handles the sample on the listener thread (--run-inline "
                  "removes that wake-up in both cases)");
  }
  if (const TransportStep* inproc = find_row(report, "in_process", mib, "10 Hz")) {
    report.findings.push_back("in-process 1 MiB p50 " + latency_text(inproc->p50_us) +
                              ", publish call p50 " + latency_text(inproc->send_call_p50_us) +
                              ": no serialisation or copy on this path (size-independent)");
  }
  for (const TransportStep& bare : report.sweep) {
    if (bare.case_id != "bare_handoff" || bare.label != "10 Hz") continue;
    const TransportStep* inproc = find_row(report, "in_process", bare.bytes, "10 Hz");
    if (inproc == nullptr) continue;
    report.findings.push_back(
        "bare thread hand-off, no framework (mutex + condition_variable to a sleeping thread, as "
        "Executor::post_message), interleaved with the in-process " + size_label(bare.bytes) +
        " 10 Hz step: p50 " + latency_text(bare.p50_us) + ", p99 " + latency_text(bare.p99_us) +
        "; send (push + notify_one) p50 " + latency_text(bare.send_call_p50_us) +
        " vs in-process p50 " + latency_text(inproc->p50_us) + ", p99 " +
        latency_text(inproc->p99_us) + ", publish call p50 " +
        latency_text(inproc->send_call_p50_us) +
        (options.run_inline ? ": run_inline skips this wake-up"
                            : ": the operating system's wake-up, not the framework, sets the "
                              "in-process latency at this rate (--run-inline skips it)"));
  }
  for (const uint32_t bytes : kSizes) {
    const TransportStep* fw = find_row(report, "framework", bytes, "max");
    const TransportStep* raw = find_row(report, "raw_dds", bytes, "max");
    if (fw == nullptr || raw == nullptr) continue;
    const double fw_hz = fw->sustainable ? fw->target_hz : 0.0;
    const double raw_hz = raw->sustainable ? raw->target_hz : 0.0;
    std::string line = "highest sustained rate (ladder step), " + size_label(bytes) +
                       ": framework " + rate_text(fw_hz) + " vs raw " + rate_text(raw_hz);
    if (fw_hz < raw_hz && !options.run_inline) {
      line += ". Besides the DDS histories both cases have (KEEP_LAST " +
              std::to_string(qos.depth) + "), the framework's sink queues each sample in its "
              "executor (" + std::to_string(qos.depth) + " slots, oldest dropped), served by a "
              "second thread that must be scheduled per sample; --depth N sets all of them";
    }
    report.findings.push_back(line);
  }
  for (const std::string& line : deserialisation_findings(options.quick ? 30 : 300)) {
    report.findings.push_back(line);
  }
  add_targets(report);
  info.load_end = read_first_line("/proc/loadavg");

  out << "\n## Results (" << info.date_utc << ")\n\n" << markdown_table(report);
  out << "\n## Framework / raw Fast DDS (2 processes)\n\n"
         "| size | rate | p50 framework/raw | p99 framework/raw |\n|---|---|---:|---:|\n";
  for (const uint32_t bytes : kSizes) {
    for (const std::string label : {"10 Hz", "20 Hz"}) {
      const TransportStep* fw = find_row(report, "framework", bytes, label);
      const TransportStep* raw = find_row(report, "raw_dds", bytes, label);
      if (fw == nullptr || raw == nullptr) continue;
      out << "| " << size_label(bytes) << " | " << label << " | " << ratio_text(fw->p50_us, raw->p50_us)
          << " | " << ratio_text(fw->p99_us, raw->p99_us) << " |\n";
    }
    const TransportStep* fw = find_row(report, "framework", bytes, "max");
    const TransportStep* raw = find_row(report, "raw_dds", bytes, "max");
    if (fw != nullptr && raw != nullptr) {
      out << "| " << size_label(bytes) << " | max rate reached | "
          << rate_text(fw->achieved_hz) << " vs " << rate_text(raw->achieved_hz) << " | |\n";
    }
  }
  out << "\n## Targets\n\n";
  for (const TargetCheck& t : report.targets) {
    out << "- " << (t.pass ? "PASS" : "MISS") << " " << t.name << ": " << t.measured << "\n";
  }
  out << "\n## Framework overhead (measured in this run)\n\n";
  for (const std::string& line : report.findings) out << "- " << line << "\n";
  out << "\nload average at start " << info.load_start << ", at end " << info.load_end
      << " (other work on this machine affects the figures)\n";

  if (!options.json_file.empty()) {
    write_json(options.json_file, report, info, plan, options);
    out << "JSON written to " << options.json_file << "\n";
  }
  const int clean_status = shm_cleanup.clean();
  out << "shared memory: `fastdds shm clean` "
      << (clean_status == 0 ? "done" : "failed (status " + std::to_string(clean_status) + ")")
      << "\n";
  out << "bench transport: complete, " << report.table.size() << " table rows\n";
  out.flush();
  return report;
}

int run_transport_sink(SinkKind kind, uint32_t domain_id, uint32_t depth, bool run_inline,
                       const std::function<bool()>& cancelled) {
  IgnoreSigpipe ignore_sigpipe;  // a vanished parent must end the loop, not the process
  const core::Deployment deployment = bench_deployment(domain_id, depth, run_inline);
  std::unique_ptr<core::runtime::Process> process;
  std::unique_ptr<RawReader> raw;
  if (kind == SinkKind::kFramework) {
    process = std::make_unique<core::runtime::Process>(deployment, "sink");
    process->start();
  } else {
    raw = std::make_unique<RawReader>(domain_id, deployment.transport, bench_qos(depth));
  }
  if (!write_all(STDOUT_FILENO, "@ready\n")) return 1;

  LineReader commands(STDIN_FILENO);
  bool running = true;
  while (running) {
    if (cancelled && cancelled()) break;
    std::string line;
    const auto result =
        commands.read_line(line, Clock::now() + std::chrono::milliseconds(100));
    if (result == LineReader::Result::kEnd) break;
    if (result == LineReader::Result::kTimeout) continue;
    std::string answer;
    if (line == "count") {
      answer = "@count " + std::to_string(SideChannel::get().count()) + "\n";
    } else if (line == "take") {
      const std::vector<Record> records = SideChannel::get().take();
      answer.reserve(records.size() * 24 + 16);
      char text[64];
      for (const Record& r : records) {
        std::snprintf(text, sizeof text, "@rec %u %lld %d\n", r.seq,
                      static_cast<long long>(r.latency_ns), r.same_buffer ? 1 : 0);
        answer += text;
      }
      answer += "@end " + std::to_string(records.size()) + "\n";
    } else if (line == "quit") {
      running = false;
      continue;
    } else {
      answer = "@error unknown command '" + line + "' (count, take, quit)\n";
    }
    if (!write_all(STDOUT_FILENO, answer)) break;
  }
  if (process) {
    process->stop();
    process.reset();
  }
  raw.reset();
  write_all(STDOUT_FILENO, "@bye\n");
  return 0;
}

}  // namespace flisp::bench

FLISP_REGISTER_COMPONENT("bench/transport_source", flisp::bench::BenchSource,
                         "benchmark only: publishes the clouds `flisp bench transport` hands it")
FLISP_REGISTER_COMPONENT("bench/transport_sink", flisp::bench::BenchSink,
                         "benchmark only: records each cloud's latency for `flisp bench transport`")

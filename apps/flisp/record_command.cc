// flisp record: records live topics of a running deployment into MCAP files,
// like `ros2 bag record`; `flisp record --recover FILE` rebuilds the summary of
// a file whose recorder was killed. The recording itself is
// components/recording (recorder.h); this file is the DDS side and the options.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "apps/flisp/commands.h"
#include "apps/flisp/dds_target_option.h"
#include "apps/flisp/number_option.h"
#include "apps/flisp/signals.h"
#include "components/recording/mcap_error.h"
#include "components/recording/mcap_recover.h"
#include "components/recording/recorder.h"
#include "components/recording/topic_filter.h"
#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/topic_inspector.h"

namespace flisp::apps {

namespace {

using recording::Recorder;

const char* kUsage =
    "usage: flisp record (-a | TOPIC...) [options]\n"
    "       flisp record --recover FILE [-o OUT]\n"
    "Records topics of a running deployment into MCAP (CDR messages, OMG IDL schemas).\n"
    "TOPIC is a name or a glob ('*' any characters, '/' included; '?' one character);\n"
    "topics that appear later are picked up while recording.\n"
    "options:\n"
    "  -a, --all             every topic with a writer\n"
    "  --exclude GLOB        leave out matching topics (repeatable; wins over TOPIC and -a)\n"
    "  -o, --output FILE     the MCAP file (default flisp_YYYYmmdd_HHMMSS.mcap); with a\n"
    "                        split, FILE_0.mcap, FILE_1.mcap, ...\n"
    "  --compression C       zstd (default), lz4 or none\n"
    "  --chunk-size N        uncompressed bytes per chunk (default 4M; K, M, G suffixes)\n"
    "  --chunk-duration S    write a chunk once it is S seconds old even if not full (default 1;\n"
    "                        bounds what a killed recorder loses)\n"
    "  --split-size N        start a new file once one reaches N bytes\n"
    "  --split-duration S    start a new file every S seconds of messages\n"
    "  --queue-size N        bytes waiting for the writer before messages are dropped (default 512M)\n"
    "  --duration S          stop after S seconds (default: at Ctrl-C / SIGTERM)\n"
    "  --gap-factor F        a topic silent for F times its usual interval (default 5; 0: never)\n"
    "                        has a gap, marked in the file (Metadata flisp.gap) when it resumes\n"
    "  --min-gap S           ... and for at least S seconds (default 0.5)\n"
    "  --deployment FILE     use its DDS domain and transport settings\n"
    "  --identity NAME       with DDS Security: whose certificate to present (default\n"
    "                        $FLISP_SECURITY_IDENTITY, else operator)\n"
    "  --domain N            DDS domain id (default: $FLISP_DOMAIN_ID, else 0)\n"
    "  --recover FILE        rebuild FILE's summary (in place, or into -o OUT): keeps every\n"
    "                        complete chunk, drops a cut-off last one\n";

struct RecordOptions {
  bool all = false;
  std::vector<std::string> patterns;
  std::vector<std::string> excludes;
  std::string output;
  std::string recover;
  recording::RecorderOptions recorder;
  double duration_s = 0.0;
  uint32_t domain_id = 0;
  core::TransportSpec transport;
};

uint64_t parse_size(const std::string& flag, const std::string& text) {
  uint64_t multiplier = 1;
  std::string digits = text;
  if (!digits.empty()) {
    const char suffix = digits.back();
    const std::map<char, uint64_t> units{{'K', 1ull << 10}, {'M', 1ull << 20}, {'G', 1ull << 30}};
    const auto unit = units.find(static_cast<char>(std::toupper(static_cast<unsigned char>(suffix))));
    if (unit != units.end()) {
      multiplier = unit->second;
      digits.pop_back();
    }
  }
  uint64_t value = 0;
  if (!parse_number(digits, UINT64_MAX / multiplier, value) || value == 0) {
    throw std::invalid_argument(flag + " '" + text + "' must be a positive number of bytes (K, M, G suffixes)");
  }
  return value * multiplier;
}

double parse_seconds(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value > 0.0) || value > 1e9) {
    throw std::invalid_argument(flag + " '" + text + "' must be a positive number of seconds");
  }
  return value;
}

std::string default_output() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char name[64];
  std::strftime(name, sizeof name, "flisp_%Y%m%d_%H%M%S.mcap", &tm);
  return name;
}

RecordOptions parse(const Args& args) {
  RecordOptions options;
  options.domain_id = default_domain_id();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(arg + " needs a value");
      return args[++i];
    };
    if (arg == "-a" || arg == "--all") {
      options.all = true;
    } else if (arg == "--exclude") {
      options.excludes.push_back(value());
    } else if (arg == "-o" || arg == "--output") {
      options.output = value();
    } else if (arg == "--compression") {
      options.recorder.writer.compression = recording::mcap::parse_compression_option(value());
    } else if (arg == "--chunk-size") {
      options.recorder.writer.chunk_size = parse_size(arg, value());
    } else if (arg == "--chunk-duration") {
      options.recorder.max_chunk_age_ns = static_cast<int64_t>(parse_seconds(arg, value()) * 1e9);
    } else if (arg == "--split-size") {
      options.recorder.split_size_bytes = parse_size(arg, value());
    } else if (arg == "--split-duration") {
      options.recorder.split_duration_ns = static_cast<int64_t>(parse_seconds(arg, value()) * 1e9);
    } else if (arg == "--queue-size") {
      options.recorder.queue_max_bytes = parse_size(arg, value());
    } else if (arg == "--gap-factor") {
      const std::string text = value();
      char* end = nullptr;
      const double factor = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(factor >= 0.0) || factor > 1e6) {
        throw std::invalid_argument(arg + " '" + text + "' must be a number >= 0 (0: no gap marking)");
      }
      options.recorder.gaps.factor = factor;
    } else if (arg == "--min-gap") {
      options.recorder.gaps.min_gap_ns = static_cast<int64_t>(parse_seconds(arg, value()) * 1e9);
    } else if (arg == "--duration") {
      options.duration_s = parse_seconds(arg, value());
    } else if (parse_dds_target_option(arg, value, options.domain_id, options.transport)) {
      // --deployment or --domain: read
    } else if (arg == "--recover") {
      options.recover = value();
    } else if (arg.rfind("-", 0) == 0) {
      throw std::invalid_argument("unknown option '" + arg + "'\n" + kUsage);
    } else {
      options.patterns.push_back(arg);
    }
  }
  if (options.recover.empty() && !options.all && options.patterns.empty()) {
    throw std::invalid_argument(std::string("name topics to record, or -a for all\n") + kUsage);
  }
  if (!options.recover.empty() && (options.all || !options.patterns.empty())) {
    throw std::invalid_argument("--recover takes a file, not topics");
  }
  return options;
}

int recover(const RecordOptions& options) {
  const std::string output = options.output.empty() ? options.recover : options.output;
  const recording::mcap::RecoverReport report = recording::mcap::recover_mcap(options.recover, output);
  std::cout << "recovered " << output << ": " << report.chunks_kept << " chunks, " << report.messages_kept
            << " messages, " << report.metadata_kept << " metadata records kept\n";
  if (report.had_data_end) {
    std::cout << "the data section was complete; the summary was rebuilt\n";
  } else {
    std::cout << "the recording ends early " << report.stopped_because << "\n";
    std::cout << report.bytes_dropped << " bytes after the last complete record dropped";
    if (report.dropped_a_chunk) {
      std::cout << ", among them a cut-off chunk: " << report.messages_lost_at_least
                << " messages in its readable part lost (at least; the rest of the chunk cannot be read)";
    }
    std::cout << "\nmessages still in the recorder's memory when it stopped (its open chunk and queue) are not in the file\n";
  }
  return kExitOk;
}

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string human_bytes(uint64_t bytes) {
  char text[32];
  if (bytes >= (1ull << 30)) std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(bytes) / (1ull << 30));
  else std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1ull << 20));
  return text;
}

// One line: elapsed, size, totals, then received/written/dropped per topic.
// "gap in 'ugv/path': no message for 5.2 s (usually every 0.10 s); resumed"
std::string gap_line(const recording::Gap& gap) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "flisp record: gap in '" << gap.topic << "': no message for "
       << static_cast<double>(gap.first_after_ns - gap.last_before_ns) * 1e-9 << " s (usually every "
       << std::setprecision(2) << static_cast<double>(gap.usual_interval_ns) * 1e-9 << " s); "
       << (gap.resumed ? "resumed" : "still silent at the end");
  return line.str();
}

std::string status_line(const Recorder& recorder, double elapsed_s) {
  std::ostringstream line;
  uint64_t written = 0, dropped = 0;
  const auto counts = recorder.counts();
  for (const auto& c : counts) {
    written += c.written;
    dropped += c.dropped;
  }
  line << std::fixed << std::setprecision(0) << "recording " << elapsed_s << " s, " << counts.size() << (counts.size() == 1 ? " topic, " : " topics, ")
       << written << " msgs, " << human_bytes(recorder.bytes_written()) << ", " << dropped << " dropped |";
  for (const auto& c : counts) line << " " << c.topic << " " << c.received << "/" << c.written << "/" << c.dropped;
  return line.str();
}

// Discovery through the TopicInspector; the recorder's readers on a
// participant of their own, named flisp-record, so that `flisp topic info`
// shows the recorder among a topic's readers.
class Session {
 public:
  Session(const RecordOptions& options, core::runtime::TopicInspector& inspector, Recorder& recorder)
      : filter_(options.all, options.patterns, options.excludes),
        inspector_(inspector),
        recorder_(recorder),
        dds_(options.domain_id, options.transport, "flisp-record",
             "host=;process=flisp-record;pid=" + std::to_string(::getpid())) {}

  // Subscribes to every selected topic with writers not subscribed yet.
  void pick_up_new_topics() {
    for (const core::runtime::TopicSummary& topic : inspector_.topics()) {
      if (topic.writers.empty() || readers_.count(topic.name) || refused_.count(topic.name)) continue;
      if (!filter_.selects(topic.name)) continue;
      std::set<std::string> types;
      for (const auto& w : topic.writers) types.insert(w.dds_type_name);
      if (types.size() > 1) {
        refuse(topic.name, "its writers disagree on the type (" + *types.begin() + ", " + *types.rbegin() + ")");
        continue;
      }
      const auto& writer = topic.writers.front();
      if (writer.idl_text.empty()) {
        std::cerr << "\nflisp record: '" << topic.name << "': its writers do not advertise IDL; recorded without a schema\n";
      }
      // Match every writer: reliable only if all are; transient-local (their
      // latched samples too) only if all are.
      const bool reliable = std::all_of(topic.writers.begin(), topic.writers.end(), [](const auto& w) { return w.reliable; });
      const bool latched =
          std::all_of(topic.writers.begin(), topic.writers.end(), [](const auto& w) { return w.transient_local; });
      const std::size_t index = recorder_.add_topic(
          {topic.name, writer.dds_type_name, writer.idl_text},
          {{"reliability", reliable ? "reliable" : "best_effort"},
           {"durability", latched ? "transient_local" : "volatile"}});
      const core::QoS qos{reliable ? core::Reliability::kReliable : core::Reliability::kBestEffort,
                          latched ? core::Durability::kTransientLocal : core::Durability::kVolatile, kReaderDepth,
                          core::WhenBusy::kQueue};
      try {
        readers_[topic.name] = dds_.create_serialized_reader(
            topic.name, writer.dds_type_name, qos, [this, index](core::runtime::SerializedSample&& sample) {
              recorder_.push(index, now_ns(), sample.source_time_ns, std::move(sample.bytes));
            });
      } catch (const std::runtime_error& error) {
        refuse(topic.name, error.what());
      }
    }
  }
  // Stops the DDS readers: no callback runs after this.
  void unsubscribe() { readers_.clear(); }

 private:
  // DDS history per reader: room for bursts while the callback queues them.
  static constexpr uint32_t kReaderDepth = 32;

  void refuse(const std::string& topic, const std::string& why) {
    refused_.insert(topic);
    std::cerr << "\nflisp record: not recording '" << topic << "': " << why << "\n";
  }
  recording::TopicFilter filter_;
  core::runtime::TopicInspector& inspector_;
  Recorder& recorder_;
  core::runtime::DdsDomain dds_;
  std::map<std::string, std::unique_ptr<core::runtime::DdsReader>> readers_;
  std::set<std::string> refused_;
};

int record(RecordOptions options, const Args& args) {
  std::mutex mutex;
  std::condition_variable cv;
  bool stop = false;
  // Signals are blocked before the DDS threads start, so they inherit the mask.
  StopSignals signals;
  signals.on_signal([&](int) {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
    cv.notify_all();
  });
  options.recorder.output_path = options.output.empty() ? default_output() : options.output;
  std::string command = "flisp record";
  for (const std::string& arg : args) command += " " + arg;
  options.recorder.metadata = {{"command", command}, {"domain_id", std::to_string(options.domain_id)}};
  core::runtime::TopicInspector inspector(options.domain_id, options.transport);
  Recorder recorder(options.recorder);
  Session session(options, inspector, recorder);
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto next_status = start + std::chrono::seconds(1);
  std::size_t gaps_reported = 0;
  std::cerr << "flisp record: writing " << recorder.files().front() << " (domain " << options.domain_id << ")\n";
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop) {
      lock.unlock();
      session.pick_up_new_topics();
      const auto now = std::chrono::steady_clock::now();
      const double elapsed_s = std::chrono::duration<double>(now - start).count();
      const auto gaps = recorder.gaps();
      for (; gaps_reported < gaps.size(); ++gaps_reported) {
        std::cerr << (tty ? "\r\033[K" : "") << gap_line(gaps[gaps_reported]) << "\n";
      }
      if (now >= next_status) {
        std::cerr << (tty ? "\r\033[K" : "") << status_line(recorder, elapsed_s) << (tty ? "" : "\n") << std::flush;
        next_status += std::chrono::seconds(1);
      }
      if (!recorder.error().empty()) break;
      lock.lock();
      if (options.duration_s > 0 && elapsed_s >= options.duration_s) break;
      cv.wait_for(lock, std::chrono::milliseconds(250), [&] { return stop; });
    }
  }
  session.unsubscribe();
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int status = kExitOk;
  try {
    recorder.close();
  } catch (const std::exception& error) {
    std::cerr << "\nflisp record: recording failed: " << error.what() << "\n";
    status = kExitFailure;
  }
  const auto gaps = recorder.gaps();
  for (; gaps_reported < gaps.size(); ++gaps_reported) std::cerr << gap_line(gaps[gaps_reported]) << "\n";
  std::cerr << (tty ? "\r\033[K" : "") << status_line(recorder, elapsed_s) << "\n";
  std::cout << "recorded " << recorder.files().size() << " file" << (recorder.files().size() == 1 ? "" : "s") << ":";
  for (const std::string& file : recorder.files()) std::cout << " " << file;
  std::cout << "\n";
  for (const auto& c : recorder.counts()) {
    std::cout << "  " << c.topic << ": received " << c.received << ", written " << c.written << ", dropped "
              << c.dropped << "\n";
  }
  std::cout << "  " << gaps.size() << (gaps.size() == 1 ? " gap" : " gaps") << " marked (flisp.gap metadata)\n";
  return status;
}

}  // namespace

int record_command(const Args& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return kExitOk;
  }
  RecordOptions options;
  try {
    options = parse(args);
  } catch (const std::invalid_argument& error) {
    std::cerr << "flisp record: " << error.what() << (std::string(error.what()).back() == '\n' ? "" : "\n");
    return kExitUsage;
  }
  if (!options.recover.empty()) return recover(options);
  return record(std::move(options), args);
}

}  // namespace flisp::apps

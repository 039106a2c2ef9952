// flisp replay FILE: publishes a recording's topics on a DDS domain at their
// recorded timing (components/recording/replay/player.h), each with a
// serialized writer of its recorded DDS type name and IDL, so running
// components of the same IDL receive them and tools decode them. Keys on a
// terminal: space pauses and resumes, s plays one message, q quits.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "apps/flisp/commands.h"
#include "apps/flisp/dds_target_option.h"
#include "apps/flisp/number_option.h"
#include "apps/flisp/signals.h"
#include "components/recording/replay/keyboard.h"
#include "components/recording/replay/open_recording.h"
#include "components/recording/replay/player.h"
#include "components/recording/replay/recorded_type.h"
#include "components/recording/replay/status_line.h"
#include "components/recording/replay/steady_clock.h"
#include "core/deployment.h"
#include "core/runtime/dds_domain.h"

namespace flisp::apps {

namespace {

namespace replay = recording::replay;

const char* kUsage =
    "usage: flisp replay FILE [options]\n"
    "Publishes the topics of a recording (MCAP or ROS 1 bag) at their recorded timing,\n"
    "each with its recorded type and IDL. On a terminal: space pauses/resumes, s plays one message\n"
    "(pausing first), q quits; a status line shows time, progress and rate.\n"
    "options:\n"
    "  --deployment FILE   use its DDS domain and transport settings\n"
    "  --identity NAME     with DDS Security: whose certificate to present (default\n"
    "                      $FLISP_SECURITY_IDENTITY, else operator)\n"
    "  --domain N          DDS domain id (default: $FLISP_DOMAIN_ID, else 0)\n"
    "  --rate R            speed factor (default 1: as recorded; 2: twice as fast)\n"
    "  --start S           skip the first S seconds of the recording\n"
    "  --duration S        play S seconds of the recording (default: to the end)\n"
    "  --loop              start over after the end (time runs on across passes)\n"
    "  --publish-time      pace by the writers' publish times instead of the log times\n"
    "  --topics P[,P...]   play only these recorded topics (names or globs: * ? [..]);\n"
    "                      may be repeated\n"
    "  --exclude P         do not play these recorded topics; may be repeated\n"
    "  --remap FROM:=TO    publish recorded topic FROM as TO; may be repeated\n"
    "  --depth N           history depth of each writer (default 10)\n"
    "  --wait-readers S    before playing, wait up to S s until every topic has a reader\n"
    "                      (e.g. a `flisp record` started just before), then 0.5 s more\n"
    "  --linger S          keep the writers S s after the last message, so reliable\n"
    "                      readers get it repaired (default 1)\n"
    "  --quiet             no status line\n";

// Status line refresh, and the longest wait while nothing else is due.
constexpr core::TimeNs kStatusPeriodNs = 250'000'000;
constexpr uint32_t kDefaultDepth = 10;
constexpr double kDefaultLingerS = 1.0;
constexpr core::TimeNs kReaderSettleNs = 500'000'000;  // --wait-readers: after the last match

struct ReplayOptions {
  std::string file;
  uint32_t domain_id = 0;
  core::TransportSpec transport;
  replay::PlayerOptions player;
  replay::TopicFilter filter;
  uint32_t depth = kDefaultDepth;
  double wait_readers_s = 0.0;
  double linger_s = kDefaultLingerS;
  bool quiet = false;
};

double parse_non_negative(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(flag + " '" + text + "' must be a non-negative number");
  }
  return value;
}

void split_patterns(const std::string& text, std::vector<std::string>& into) {
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    if (end > begin) into.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
}

ReplayOptions parse(const Args& args) {
  ReplayOptions options;
  options.domain_id = default_domain_id();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(arg + " needs a value\n" + kUsage);
      return args[++i];
    };
    if (parse_dds_target_option(arg, value, options.domain_id, options.transport)) {
      // --deployment or --domain: read
    } else if (arg == "--rate") {
      options.player.rate = parse_non_negative(arg, value());
    } else if (arg == "--start") {
      options.player.start_offset_ns = core::seconds_to_ns(parse_non_negative(arg, value()));
    } else if (arg == "--duration") {
      options.player.duration_ns = core::seconds_to_ns(parse_non_negative(arg, value()));
    } else if (arg == "--loop") {
      options.player.loop = true;
    } else if (arg == "--publish-time") {
      options.player.timing = replay::TimingSource::kPublishTime;
    } else if (arg == "--topics") {
      split_patterns(value(), options.filter.include);
    } else if (arg == "--exclude") {
      split_patterns(value(), options.filter.exclude);
    } else if (arg == "--remap") {
      options.filter.renames.push_back(replay::parse_rename(value()));
    } else if (arg == "--depth") {
      uint64_t depth = 0;
      if (!parse_number(value(), 10000, depth) || depth < 1) {
        throw std::invalid_argument("--depth '" + args[i] + "' must be an integer 1..10000");
      }
      options.depth = static_cast<uint32_t>(depth);
    } else if (arg == "--wait-readers") {
      options.wait_readers_s = parse_non_negative(arg, value());
    } else if (arg == "--linger") {
      options.linger_s = parse_non_negative(arg, value());
    } else if (arg == "--quiet") {
      options.quiet = true;
    } else if (arg.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option '" + arg + "'\n" + kUsage);
    } else if (options.file.empty()) {
      options.file = arg;
    } else {
      throw std::invalid_argument("one recording at a time ('" + options.file + "', then '" + arg +
                                  "')\n" + kUsage);
    }
  }
  if (options.file.empty()) throw std::invalid_argument(kUsage);
  const std::string problem = options.player.validate();
  if (!problem.empty()) throw std::invalid_argument(problem);
  return options;
}

timespec to_timespec(core::TimeNs ns) {
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// Wakes the playback loop from the signal thread.
class WakePipe {
 public:
  WakePipe() {
    if (pipe(fds_) != 0) throw std::runtime_error("flisp replay: cannot create a pipe");
  }
  ~WakePipe() {
    close(fds_[0]);
    close(fds_[1]);
  }
  void wake() {
    const char byte = 1;
    [[maybe_unused]] const ssize_t written = write(fds_[1], &byte, 1);
  }
  int read_fd() const { return fds_[0]; }
  /// Waits up to `timeout_ns` for a wake().
  void wait(core::TimeNs timeout_ns) const {
    pollfd fd{fds_[0], POLLIN, 0};
    const timespec timeout = to_timespec(timeout_ns);
    ppoll(&fd, 1, &timeout, nullptr);
  }

 private:
  int fds_[2] = {-1, -1};
};

// The playback loop: publishes due messages, waits for the next one or a key.
class ReplayLoop {
 public:
  ReplayLoop(replay::Player& player, const replay::SteadyClock& clock,
             std::vector<std::unique_ptr<core::runtime::DdsWriter>>& writers, bool show_status,
             bool looping)
      : player_(player),
        clock_(clock),
        writers_(writers),
        keyboard_(STDIN_FILENO),
        show_status_(show_status),
        looping_(looping) {}

  // Until the end, q, or a stop signal; returns the bytes published.
  uint64_t run(WakePipe& wake, const std::atomic<bool>& stop) {
    replay::PlayedMessage message;
    uint64_t bytes = 0;
    core::TimeNs next_status = clock_.now();
    while (!stop && !quit_) {
      const replay::PollResult result = player_.poll(message);
      const core::TimeNs now = clock_.now();
      if (show_status_ && now >= next_status) {
        print_status();
        next_status = now + kStatusPeriodNs;
      }
      if (result.state == replay::PlayerState::kFinished) break;
      if (result.state == replay::PlayerState::kMessage) {
        writers_[message.output]->write_serialized(message.message.data);
        bytes += message.message.data.size();
        if (keyboard_.active()) wait_for_input(wake, 0);  // keys also while catching up
        continue;
      }
      const core::TimeNs until =
          result.state == replay::PlayerState::kWaiting ? std::min(result.due_ns, next_status) : next_status;
      wait_for_input(wake, std::max<core::TimeNs>(until - now, 0));
    }
    if (show_status_) {
      print_status();
      std::cerr << "\n";
    }
    return bytes;
  }

 private:
  void wait_for_input(WakePipe& wake, core::TimeNs timeout_ns) {
    pollfd fds[2] = {{wake.read_fd(), POLLIN, 0}, {STDIN_FILENO, POLLIN, 0}};
    const nfds_t count = keyboard_.active() ? 2 : 1;
    const timespec timeout = to_timespec(timeout_ns);
    if (ppoll(fds, count, &timeout, nullptr) <= 0) return;
    if (count == 2 && (fds[1].revents & POLLIN)) {
      char keys[16];
      const ssize_t n = read(STDIN_FILENO, keys, sizeof keys);
      for (ssize_t i = 0; i < n; ++i) {
        if (replay::apply_key(keys[i], player_) == replay::KeyResult::kQuit) quit_ = true;
      }
    }
  }

  void print_status() const {
    std::cerr << "\r" << replay::format_status(player_.status(), looping_) << "\033[K" << std::flush;
  }

  replay::Player& player_;
  const replay::SteadyClock& clock_;
  std::vector<std::unique_ptr<core::runtime::DdsWriter>>& writers_;
  replay::RawTerminal keyboard_;
  bool show_status_;
  bool looping_;
  bool quit_ = false;
};

// Waits until every writer has a matched reader, or the timeout; false on timeout.
bool wait_for_readers(const std::vector<std::unique_ptr<core::runtime::DdsWriter>>& writers,
                      double timeout_s, const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!stop) {
    bool all = true;
    for (const auto& writer : writers) all = all && writer->has_matched_readers();
    if (all) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

int replay_command(const Args& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return kExitOk;
  }
  const ReplayOptions options = parse(args);

  StopSignals signals;  // before any thread starts, so all threads inherit the mask
  std::atomic<bool> stop{false};
  WakePipe wake;
  signals.on_signal([&](int) {
    stop = true;
    wake.wake();
  });
  struct DetachHandler {  // before `wake` and `stop` go away
    StopSignals& signals;
    ~DetachHandler() { signals.on_signal(nullptr); }
  } detach{signals};

  const std::unique_ptr<recording::MessageSource> source = replay::open_recording(options.file);
  replay::SteadyClock clock;
  replay::Player player(*source, replay::select_topics(source->topics(), options.filter), options.player,
                        clock);

  core::runtime::DdsDomain domain(options.domain_id, options.transport, "flisp-replay",
                                  "host=;process=flisp-replay;pid=" + std::to_string(getpid()));
  const core::QoS qos{core::Reliability::kReliable, core::Durability::kVolatile, options.depth,
                      core::WhenBusy::kKeepLatest};
  std::vector<std::unique_ptr<core::runtime::DdsWriter>> writers;
  for (const replay::PlayedTopic& topic : player.topics()) {
    try {
      replay::build_type_for(topic.recorded);
    } catch (const std::invalid_argument& error) {
      // Still published (tools decode it by its IDL); components of this build will not match it.
      std::cerr << "flisp replay: warning: " << error.what() << "\n";
    }
    writers.push_back(domain.create_serialized_writer(topic.name, topic.recorded.dds_type_name,
                                                      topic.recorded.idl_text, qos));
    std::cout << "flisp replay: " << topic.name
              << (topic.name == topic.recorded.topic ? "" : " (recorded as " + topic.recorded.topic + ")")
              << "  " << topic.recorded.dds_type_name << "\n";
  }
  std::cout << std::flush;
  if (options.wait_readers_s > 0.0) {
    if (wait_for_readers(writers, options.wait_readers_s, stop)) {
      // A writer sees the match before the reader has matched it back; what it
      // writes in between does not reach a volatile reader.
      wake.wait(kReaderSettleNs);
    } else if (!stop) {
      std::cerr << "flisp replay: warning: not every topic has a reader after " << options.wait_readers_s
                << " s; playing anyway\n";
    }
  }

  const bool show_status = !options.quiet && isatty(STDERR_FILENO);
  ReplayLoop loop(player, clock, writers, show_status, options.player.loop);
  const core::TimeNs started = clock.now();
  const uint64_t bytes = loop.run(wake, stop);
  const double elapsed_s = core::ns_to_seconds(clock.now() - started);
  const replay::PlayerStatus status = player.status();
  std::cout << "flisp replay: " << status.messages << " messages, " << bytes << " bytes in " << elapsed_s
            << " s" << (status.finished ? "" : " (stopped before the end)") << "\n"
            << std::flush;

  // Reliable readers may still be repairing the last samples (there is no
  // wait for acknowledgements on our writers): keep them a moment.
  if (!stop && options.linger_s > 0.0) wake.wait(core::seconds_to_ns(options.linger_s));
  return kExitOk;
}

}  // namespace flisp::apps

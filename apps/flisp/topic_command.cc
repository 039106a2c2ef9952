// flisp topic list | echo TOPIC | hz TOPIC | info TOPIC, like `ros2 topic`,
// against any running deployment on the same DDS domain.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include "apps/flisp/commands.h"
#include "apps/flisp/dds_target_option.h"
#include "apps/flisp/signals.h"
#include "core/deployment.h"
#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/introspection/value_render.h"
#include "core/runtime/topic_inspector.h"
#include "core/type_info.h"
#include "flisp/msg/health.h"

namespace flisp::apps {

namespace {

using core::runtime::TopicInspector;

struct TopicOptions {
  std::string verb;
  std::string topic;
  uint32_t domain_id = 0;
  core::TransportSpec transport;
  double settle_s = 1.5;     // discovery wait before answering
  double duration_s = 0.0;   // echo/hz: stop after this long (0 = until Ctrl-C)
  uint64_t count = 0;        // echo: stop after this many samples (0 = unlimited)
  bool json = false;
  bool full = false;         // echo: every array element, bytes as numbers
};

// echo/hz: how long to wait for a writer of the topic to be discovered.
constexpr std::chrono::milliseconds kWriterWait(10000);

const char* kUsage =
    "usage: flisp topic list [options]\n"
    "       flisp topic echo TOPIC [--count N] [--json] [--full] [options]\n"
    "       flisp topic hz TOPIC [options]   (rate by the writers' timestamps)\n"
    "       flisp topic info TOPIC [options]\n"
    "options:\n"
    "  --deployment FILE  use its DDS domain and transport settings\n"
    "  --identity NAME    with DDS Security: whose certificate to present (default\n"
    "                     $FLISP_SECURITY_IDENTITY, else operator)\n"
    "  --domain N         DDS domain id (default: $FLISP_DOMAIN_ID, else 0)\n"
    "  --settle S         list/info: seconds to wait for discovery (default 1.5);\n"
    "                     echo/hz wait up to 10 s for a writer of the topic\n"
    "  --duration S       echo/hz: stop after S seconds (default: at Ctrl-C)\n";

uint64_t parse_count(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0') {
    throw std::invalid_argument(flag + " '" + text + "' must be a whole number of messages");
  }
  return value;
}

double parse_seconds(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(flag + " '" + text + "' must be a non-negative number of seconds");
  }
  return value;
}

TopicOptions parse(const Args& args) {
  TopicOptions options;
  options.domain_id = default_domain_id();
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(arg + " needs a value");
      return args[++i];
    };
    if (parse_dds_target_option(arg, value, options.domain_id, options.transport)) {
      // --deployment or --domain: read
    } else if (arg == "--settle") {
      options.settle_s = parse_seconds(arg, value());
    } else if (arg == "--duration") {
      options.duration_s = parse_seconds(arg, value());
    } else if (arg == "--count") {
      options.count = parse_count(arg, value());
    } else if (arg == "--json") {
      options.json = true;
    } else if (arg == "--full") {
      options.full = true;
    } else if (arg.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option '" + arg + "'\n" + kUsage);
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.empty()) throw std::invalid_argument(kUsage);
  options.verb = positional[0];
  if (positional.size() > 1) options.topic = positional[1];
  const bool needs_topic = options.verb != "list";
  if (positional.size() != (needs_topic ? 2u : 1u)) throw std::invalid_argument(kUsage);
  return options;
}

std::string process_of(const core::runtime::DiscoveredEndpoint& endpoint) {
  // participant_info is "host=..;process=..;pid=.."
  const std::string& info = endpoint.participant_info;
  const auto start = info.find("process=");
  if (start == std::string::npos) return endpoint.participant.empty() ? "?" : endpoint.participant;
  const auto end = info.find(';', start);
  return info.substr(start + 8, end == std::string::npos ? std::string::npos : end - start - 8);
}

int list(TopicInspector& inspector) {
  for (const auto& topic : inspector.topics()) {
    std::cout << std::left << std::setw(32) << topic.name << " ";
    for (std::size_t i = 0; i < topic.dds_type_names.size(); ++i) {
      std::cout << (i ? ", " : "") << topic.dds_type_names[i];
    }
    std::cout << "  (" << topic.writers.size() << " writer" << (topic.writers.size() == 1 ? "" : "s")
              << ", " << topic.readers.size() << " reader" << (topic.readers.size() == 1 ? "" : "s")
              << ")\n";
  }
  return kExitOk;
}

int info(TopicInspector& inspector, const TopicOptions& options) {
  const auto topic = inspector.topic(options.topic);
  if (topic.name.empty()) {
    std::cerr << "flisp topic info: nobody writes or reads '" << options.topic << "'\n";
    return kExitFailure;
  }
  std::cout << "topic: " << topic.name << "\n";
  for (const auto& type : topic.dds_type_names) {
    const auto split = core::split_dds_type_name(type);
    std::cout << "type: " << split.idl_name << " (hash " << (split.type_hash.empty() ? "none" : split.type_hash)
              << ")\n";
  }
  if (topic.dds_type_names.size() > 1) {
    std::cout << "WARNING: endpoints disagree on the type; they do not exchange data\n";
  }
  auto print_endpoints = [](const char* title, const auto& endpoints) {
    std::cout << title << " (" << endpoints.size() << "):\n";
    for (const auto& e : endpoints) {
      std::cout << "  " << process_of(e) << "  [" << e.participant_info << "]  "
                << (e.reliable ? "reliable" : "best_effort") << " "
                << (e.transient_local ? "transient_local" : "volatile")
                << (e.same_host ? "  same host" : "  other host") << "\n";
    }
  };
  print_endpoints("writers", topic.writers);
  print_endpoints("readers", topic.readers);
  // Which path each connection took, as the processes themselves report it.
  std::cout << "connections (from component health):\n";
  bool any = false;
  for (const msg::ComponentHealth& health : inspector.health()) {
    for (const msg::PortHealth& port : health.ports()) {
      if (port.topic() != topic.name) continue;
      any = true;
      std::cout << "  " << health.process() << "/" << health.component_name() << " "
                << (port.direction() == msg::PORT_INPUT ? "input " : "output ") << port.port()
                << ": " << port.route() << " (" << port.local_peers() << " in process, "
                << port.remote_peers() << " remote), " << port.messages() << " messages";
      if (port.direction() == msg::PORT_INPUT) std::cout << ", " << port.dropped() << " dropped";
      std::cout << "\n";
    }
  }
  if (!any) std::cout << "  (no component health received for this topic yet)\n";
  return kExitOk;
}

// Runs until --duration, --count, or a stop signal.
class StopWhen {
 public:
  explicit StopWhen(double duration_s) : duration_s_(duration_s) {
    signals_.on_signal([this](int) { stop(); });
  }
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    cv_.notify_all();
  }
  // Calls `tick` about once a second until stopped.
  void wait(const std::function<void()>& tick) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopped_) {
      cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stopped_; });
      if (stopped_) break;
      lock.unlock();
      tick();
      lock.lock();
      if (duration_s_ > 0 && std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(duration_s_)) break;
    }
  }

 private:
  StopSignals signals_;
  double duration_s_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopped_ = false;
};

int echo(TopicInspector& inspector, const TopicOptions& options, StopWhen& stop) {
  std::mutex print_mutex;
  uint64_t printed = 0;
  introspection::TypeTable types;
  std::string type_name;
  introspection::RenderOptions render;
  if (options.full) {
    render.max_array_elements = 0;
    render.bytes_as_summary = false;
  }
  auto subscription = inspector.subscribe(options.topic, [&](core::runtime::SerializedSample&& sample) {
    std::lock_guard<std::mutex> lock(print_mutex);
    if (type_name.empty()) return;  // arrived before the IDL was parsed
    if (options.count > 0 && printed >= options.count) return;
    try {
      const auto value = introspection::decode_cdr(types, type_name, sample.bytes.data(), sample.bytes.size());
      std::cout << (options.json ? introspection::to_json(value, render) + "\n"
                                 : introspection::to_yaml(value, render) + "---\n")
                << std::flush;
    } catch (const introspection::DecodeError& error) {
      std::cerr << "flisp topic echo: cannot decode a " << sample.bytes.size() << "-byte sample: "
                << error.what() << "\n";
    }
    if (options.count > 0 && ++printed >= options.count) stop.stop();
  });
  if (subscription.idl_text.empty()) {
    throw std::runtime_error("the writers of '" + options.topic +
                             "' do not advertise their IDL, so their samples cannot be decoded");
  }
  {
    std::lock_guard<std::mutex> lock(print_mutex);
    types = introspection::parse_idl(subscription.idl_text, subscription.dds_type_name);
    type_name = core::split_dds_type_name(subscription.dds_type_name).idl_name;
  }
  stop.wait([] {});
  return kExitOk;
}

// Mean, min, max and standard deviation of the gaps between sorted times (s).
struct PeriodStats {
  double mean = 0.0, min = 0.0, max = 0.0, std_dev = 0.0;
};

PeriodStats period_stats(std::vector<double> times_s) {
  std::sort(times_s.begin(), times_s.end());
  std::vector<double> periods;
  for (std::size_t i = 1; i < times_s.size(); ++i) periods.push_back(times_s[i] - times_s[i - 1]);
  PeriodStats stats;
  for (double p : periods) stats.mean += p;
  stats.mean /= static_cast<double>(periods.size());
  for (double p : periods) stats.std_dev += (p - stats.mean) * (p - stats.mean);
  stats.std_dev = std::sqrt(stats.std_dev / static_cast<double>(periods.size()));
  stats.min = *std::min_element(periods.begin(), periods.end());
  stats.max = *std::max_element(periods.begin(), periods.end());
  return stats;
}

double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The rate is taken from the writers' source timestamps: a reader that was
// starved for a moment receives a burst, and arrival times alone would then
// report a rate the writer never had. The arrival rate and jitter are shown
// beside it, as they are what a consumer on this host sees.
int hz(TopicInspector& inspector, const TopicOptions& options, StopWhen& stop) {
  struct Arrival {
    double received_s;  // steady clock of this process
    double written_s;   // the writer's source timestamp
  };
  std::mutex mutex;
  std::vector<Arrival> arrivals;  // the last 10 s
  auto subscription = inspector.subscribe(options.topic, [&](core::runtime::SerializedSample&& sample) {
    const double now = steady_now_s();
    std::lock_guard<std::mutex> lock(mutex);
    arrivals.push_back({now, static_cast<double>(sample.source_time_ns) * 1e-9});
  });
  stop.wait([&] {
    std::lock_guard<std::mutex> lock(mutex);
    const double now = steady_now_s();
    arrivals.erase(arrivals.begin(), std::find_if(arrivals.begin(), arrivals.end(),
                                                  [&](const Arrival& a) { return a.received_s >= now - 10.0; }));
    if (arrivals.size() < 2) {
      std::cout << "no new messages\n" << std::flush;
      return;
    }
    std::vector<double> written, received;
    for (const Arrival& a : arrivals) {
      written.push_back(a.written_s);
      received.push_back(a.received_s);
    }
    const PeriodStats sent = period_stats(written);
    const PeriodStats got = period_stats(received);
    std::cout << std::fixed << std::setprecision(3) << "average rate: " << 1.0 / sent.mean << " Hz\n"
              << "\tmin: " << sent.min << "s max: " << sent.max << "s std dev: " << sent.std_dev
              << "s window: " << arrivals.size() << "\n"
              << "\treceived: " << 1.0 / got.mean << " Hz, arrival std dev: " << got.std_dev << "s\n"
              << std::flush;
  });
  return kExitOk;
}

}  // namespace

int topic_command(const Args& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return kExitOk;
  }
  TopicOptions options;
  try {
    options = parse(args);
  } catch (const std::invalid_argument& error) {
    std::cerr << "flisp topic: " << error.what() << (std::string(error.what()).back() == '\n' ? "" : "\n");
    return kExitUsage;
  }
  // Signals are blocked before the DDS threads start, so they inherit the mask.
  StopWhen stop(options.duration_s);
  TopicInspector inspector(options.domain_id, options.transport);
  const std::chrono::milliseconds settle(static_cast<int64_t>(options.settle_s * 1000));
  if (options.verb == "echo" || options.verb == "hz") {
    // Wait for what we need rather than for a fixed time.
    inspector.wait_for_writer(options.topic, std::max(settle, kWriterWait));
  } else {
    inspector.discover(settle);
  }
  if (options.verb == "list") return list(inspector);
  if (options.verb == "info") return info(inspector, options);
  if (options.verb == "echo") return echo(inspector, options, stop);
  if (options.verb == "hz") return hz(inspector, options, stop);
  std::cerr << "flisp topic: unknown verb '" << options.verb << "'\n" << kUsage;
  return kExitUsage;
}

}  // namespace flisp::apps

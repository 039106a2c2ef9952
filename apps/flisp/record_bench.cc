// flisp bench record: the recorder as deployed. This process publishes
// simulator-sized OS1-64 clouds (64 x 1024, 48-byte points: 3 MiB) at 10 Hz and
// IMU samples at 100 Hz over DDS for N seconds; a child `flisp record os/points
// os/imu --compression lz4` (this same program) records them. Prints what was
// lost (published - recorded, from the file), the recorder's CPU while
// recording (from /proc, as % of one core), the file's size, and then the
// replay path on that file as fast as it goes: reading alone, and reading plus
// publishing through `flisp replay`'s serialized writers (no reader matched:
// what the replay itself costs).
#include "apps/flisp/record_bench.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/flisp/number_option.h"
#include "apps/flisp/signals.h"
#include "components/point_cloud_utils/ouster_point_layout.h"
#include "components/recording/replay/cdr_deserializer.h"
#include "components/recording/replay/open_recording.h"
#include "components/recording/replay/player.h"
#include "components/recording/replay/steady_clock.h"
#include "core/runtime/dds_domain.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"

extern char** environ;

namespace flisp::apps {

namespace {

namespace replay = recording::replay;
using SteadyTime = std::chrono::steady_clock;

const char* kUsage =
    "usage: flisp bench record [--seconds N] [--domain N]\n"
    "  `flisp record --compression lz4` (a child process) on OS1-64 clouds of the simulator's\n"
    "  size (64 x 1024 x 48 bytes) at 10 Hz and IMU at 100 Hz, published over DDS by this\n"
    "  process for N seconds; then the replay path on the recording as fast as it goes.\n"
    "  Prints messages lost (target 0), the recorder's CPU as % of one core (target < 20 %),\n"
    "  the file size, and replay throughput in MB/s (reading; reading + publishing).\n"
    "options:\n"
    "  --seconds N  recording time (default 10)\n"
    "  --domain N   DDS domain of the benchmark (default 94)\n";

constexpr uint32_t kBeams = 64;
constexpr uint32_t kColumns = 1024;
constexpr int kImuPerCloud = 10;      // 100 Hz IMU, 10 Hz clouds
constexpr auto kImuPeriod = std::chrono::milliseconds(10);
constexpr double kCpuTargetPercent = 20.0;
constexpr auto kMatchTimeout = std::chrono::seconds(30);
constexpr auto kDrainTime = std::chrono::seconds(1);  // before the recorder is stopped
constexpr auto kSettleAfterMatch = std::chrono::seconds(1);

// A tunnel-like scan (13 m tube around the sensor, range noise), so the
// compressor sees data like the simulator's rather than zeros or noise.
msg::PointCloud tunnel_cloud(std::mt19937& random, uint32_t frame) {
  msg::PointCloud cloud = cloud::make_ouster_cloud(kBeams, kColumns);  // the simulator's layout
  cloud.is_dense(false);
  cloud.header().frame_id("os_lidar");
  cloud.header().seq(frame);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (uint32_t beam = 0; beam < kBeams; ++beam) {
    const float altitude = (16.611f - 33.222f * static_cast<float>(beam) / (kBeams - 1)) * 0.0174533f;
    for (uint32_t column = 0; column < kColumns; ++column) {
      const float azimuth = 6.2831853f * static_cast<float>(column) / kColumns;
      const float range = std::min(6.5f / std::max(std::abs(std::sin(altitude)), 0.05f), 120.0f) + noise(random);
      cloud::OusterPoint point;
      point.x = range * std::cos(altitude) * std::cos(azimuth);
      point.y = range * std::cos(altitude) * std::sin(azimuth);
      point.z = range * std::sin(altitude);
      point.intensity = 100.0f + 50.0f * std::sin(0.1f * static_cast<float>(column + frame));
      point.t_ns = column * 97656;  // 100 ms over the columns
      point.reflectivity = static_cast<uint16_t>(20 + beam % 30);
      point.ring = static_cast<uint16_t>(beam);
      point.ambient = static_cast<uint16_t>(300 + column % 50);
      point.range_mm = static_cast<uint32_t>(range * 1000.0f);
      cloud::set_ouster_point(cloud, static_cast<std::size_t>(beam) * kColumns + column, point);
    }
  }
  return cloud;
}

// utime + stime of process `pid` [s] from /proc/<pid>/stat.
double process_cpu_s(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto after_name = text.rfind(')');  // the command name may hold spaces
  if (after_name == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(after_name + 2));
  std::string skip;
  for (int i = 3; i < 14; ++i) fields >> skip;  // state .. cmajflt (fields 3..13)
  unsigned long long utime = 0, stime = 0;
  fields >> utime >> stime;
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Starts `argv` with its output (stdout and stderr) into `log_file`.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log_file) {
  std::vector<char*> raw;
  for (const std::string& arg : argv) raw.push_back(const_cast<char*>(arg.c_str()));
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(failed));
  return pid;
}

double seconds_since(SteadyTime::time_point start) {
  return std::chrono::duration<double>(SteadyTime::now() - start).count();
}

std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

struct ReplayThroughput {
  uint64_t bytes = 0;
  double read_s = 0.0;
  double read_publish_s = 0.0;
};

// The file read through open_recording(), then again through the unpaced
// player into serialized writers, as `flisp replay` publishes: on a participant
// of its own, as there (one participant cannot carry a type both typed, as
// the benchmark's publisher does, and serialized).
ReplayThroughput measure_replay(const std::string& file, uint32_t domain_id) {
  core::runtime::DdsDomain domain(domain_id, core::TransportSpec{}, "flisp-bench-replay",
                                  "host=;process=flisp-bench-replay;pid=" + std::to_string(getpid()));
  ReplayThroughput result;
  for (int pass = 0; pass < 2; ++pass) {  // the first warms the allocator and page cache
    const auto source = replay::open_recording(file);
    recording::RecordedMessage message;
    result.bytes = 0;
    const auto start = SteadyTime::now();
    while (source->next(message)) result.bytes += message.data.size();
    result.read_s = seconds_since(start);
  }
  const auto source = replay::open_recording(file);
  replay::SteadyClock clock;
  replay::PlayerOptions options;
  options.paced = false;
  replay::Player player(*source, replay::select_topics(source->topics(), {}), options, clock);
  std::vector<std::unique_ptr<core::runtime::DdsWriter>> writers;
  const core::QoS qos{core::Reliability::kReliable, core::Durability::kVolatile, 10, core::WhenBusy::kKeepLatest};
  for (const replay::PlayedTopic& topic : player.topics()) {
    writers.push_back(domain.create_serialized_writer("bench/replay/" + topic.name, topic.recorded.dds_type_name,
                                                      topic.recorded.idl_text, qos));
  }
  replay::PlayedMessage message;
  const auto start = SteadyTime::now();
  while (player.poll(message).state == replay::PlayerState::kMessage) {
    writers[message.output]->write_serialized(message.message.data);
  }
  result.read_publish_s = seconds_since(start);
  return result;
}

}  // namespace

int record_bench(const Args& args) {
  uint64_t seconds = 10;
  uint64_t domain_id = 94;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kUsage;
      return kExitOk;
    } else if (args[i] == "--seconds" && i + 1 < args.size()) {
      if (!parse_number(args[++i], 3600, seconds) || seconds < 1) {
        std::cerr << "flisp bench: --seconds '" << args[i] << "' must be an integer 1..3600\n";
        return kExitUsage;
      }
    } else if (args[i] == "--domain" && i + 1 < args.size()) {
      if (!parse_number(args[++i], 232, domain_id)) {
        std::cerr << "flisp bench: --domain '" << args[i] << "' must be an integer 0..232\n";
        return kExitUsage;
      }
    } else {
      std::cerr << "flisp bench: unexpected argument '" << args[i] << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }
  StopSignals signals;  // before any thread starts
  std::atomic<bool> stop{false};
  signals.on_signal([&stop](int) { stop = true; });

  const std::string dir = std::filesystem::temp_directory_path() / ("flisp_bench_record_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/bench.mcap";
  const std::string domain_text = std::to_string(domain_id);

  // Default transport settings on both sides, as `flisp record --domain N` runs.
  core::runtime::DdsDomain domain(static_cast<uint32_t>(domain_id), core::TransportSpec{}, "flisp-bench-record",
                                  "host=;process=flisp-bench-record;pid=" + std::to_string(getpid()));
  const core::QoS qos{core::Reliability::kReliable, core::Durability::kVolatile, 10, core::WhenBusy::kKeepLatest};
  auto cloud_writer = domain.create_writer("os/points", core::type_info<msg::PointCloud>(), qos);
  auto imu_writer = domain.create_writer("os/imu", core::type_info<msg::Imu>(), qos);

  const pid_t recorder = spawn({"/proc/self/exe", "record", "os/points", "os/imu", "--compression", "lz4",
                                "--domain", domain_text, "-o", file},
                               dir + "/record.log");
  int recorder_status = -1;
  auto reap = [&] {
    if (recorder_status == -1 && waitpid(recorder, &recorder_status, 0) != recorder) recorder_status = -2;
  };
  const auto matched_deadline = SteadyTime::now() + kMatchTimeout;
  while (!stop && !(cloud_writer->has_matched_readers() && imu_writer->has_matched_readers())) {
    if (SteadyTime::now() > matched_deadline) {
      kill(recorder, SIGKILL);
      reap();
      std::cerr << "flisp bench: the recorder did not subscribe within 30 s; its output is in " << dir
                << "/record.log\n";
      return kExitFailure;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // A writer sees the match before the reader has matched it back; what it
  // writes in between does not reach a volatile reader (the first ~10 IMU
  // samples, seen in runs without this pause).
  std::this_thread::sleep_for(kSettleAfterMatch);

  std::mt19937 random(1);
  msg::PointCloud cloud = tunnel_cloud(random, 0);
  const uint64_t cloud_bytes = cloud.data().size();
  msg::Imu imu;
  imu.header().frame_id("os_imu");
  imu.linear_acceleration().z(9.81);
  uint64_t clouds_sent = 0, imus_sent = 0;
  const double cpu_before = process_cpu_s(recorder);
  const auto start = SteadyTime::now();
  auto next = start;
  for (uint64_t tick = 0; !stop && tick < seconds * 100; ++tick) {
    std::this_thread::sleep_until(next);
    next += kImuPeriod;
    const core::TimeNs now = core::seconds_to_ns(seconds_since(start));
    imu.header().seq(static_cast<uint32_t>(imus_sent));
    imu.header().stamp(core::to_msg_time(now));
    imu_writer->write(&imu);
    ++imus_sent;
    if (tick % kImuPerCloud == 0) {
      cloud.header().seq(static_cast<uint32_t>(clouds_sent));
      cloud.header().stamp(core::to_msg_time(now));
      cloud.data()[static_cast<std::size_t>(clouds_sent % cloud_bytes)] ^= 0x5A;  // no two frames alike
      cloud_writer->write(&cloud);
      ++clouds_sent;
    }
  }
  const double publish_s = seconds_since(start);
  std::this_thread::sleep_for(kDrainTime);
  const double cpu_recording = process_cpu_s(recorder) - cpu_before;
  const double recording_wall_s = seconds_since(start);
  kill(recorder, SIGINT);
  reap();
  if (stop) {
    std::cerr << "flisp bench: interrupted\n";
    return 128 + 2;
  }
  if (!WIFEXITED(recorder_status) || WEXITSTATUS(recorder_status) != 0) {
    std::cerr << "flisp bench: flisp record failed (wait status " << recorder_status << "); its output is in "
              << dir << "/record.log\n";
    return kExitFailure;
  }

  // What reached the file, by header.seq: which messages were lost, not just how many.
  std::vector<bool> cloud_seen(clouds_sent, false), imu_seen(imus_sent, false);
  uint64_t clouds_recorded = 0, imus_recorded = 0;
  {
    const auto source = replay::open_recording(file);
    const replay::CdrDeserializer clouds(core::type_info<msg::PointCloud>());
    const replay::CdrDeserializer imus(core::type_info<msg::Imu>());
    recording::RecordedMessage message;
    while (source->next(message)) {
      if (source->topics().at(message.topic_index).topic == "os/points") {
        ++clouds_recorded;
        const auto seq = std::static_pointer_cast<const msg::PointCloud>(clouds.deserialize(message.data))->header().seq();
        if (seq < cloud_seen.size()) cloud_seen[seq] = true;
      } else {
        ++imus_recorded;
        const auto seq = std::static_pointer_cast<const msg::Imu>(imus.deserialize(message.data))->header().seq();
        if (seq < imu_seen.size()) imu_seen[seq] = true;
      }
    }
  }
  auto missing = [](const std::vector<bool>& seen) {
    std::string text;
    int listed = 0;
    for (std::size_t i = 0; i < seen.size() && listed < 8; ++i) {
      if (!seen[i]) text += (listed++ ? ", " : "") + std::to_string(i);
    }
    return text.empty() ? std::string("none") : text;
  };
  const uint64_t file_bytes = std::filesystem::file_size(file);
  const uint64_t lost = (clouds_sent - std::min(clouds_sent, clouds_recorded)) +
                        (imus_sent - std::min(imus_sent, imus_recorded));
  const double cpu_percent = 100.0 * cpu_recording / recording_wall_s;
  const ReplayThroughput replayed = measure_replay(file, static_cast<uint32_t>(domain_id));
  const double mb = static_cast<double>(replayed.bytes) / 1e6;
  std::filesystem::remove_all(dir);

  std::cout << "## flisp bench record (" << seconds << " s, lz4)\n\n"
            << "| measure | value |\n|---|---|\n"
            << "| clouds published / recorded | " << clouds_sent << " / " << clouds_recorded << " ("
            << fixed(static_cast<double>(cloud_bytes) / (1 << 20), 2) << " MiB each, "
            << fixed(clouds_sent / publish_s, 1) << " Hz) |\n"
            << "| IMU published / recorded | " << imus_sent << " / " << imus_recorded << " ("
            << fixed(imus_sent / publish_s, 1) << " Hz) |\n"
            << "| messages lost | " << lost << " (seq of the first lost: clouds " << missing(cloud_seen)
            << "; IMU " << missing(imu_seen) << ") |\n"
            << "| recorder CPU | " << fixed(cpu_percent, 1) << " % of one core (" << fixed(cpu_recording, 2)
            << " s over " << fixed(recording_wall_s, 1) << " s) |\n"
            << "| recorded data rate | " << fixed(mb / publish_s, 1) << " MB/s |\n"
            << "| file | " << fixed(static_cast<double>(file_bytes) / 1e6, 1) << " MB ("
            << fixed(100.0 * static_cast<double>(file_bytes) / static_cast<double>(replayed.bytes), 0)
            << " % of the messages' bytes) |\n"
            << "| replay: reading | " << fixed(mb / replayed.read_s, 0) << " MB/s |\n"
            << "| replay: reading + publishing | " << fixed(mb / replayed.read_publish_s, 0) << " MB/s ("
            << fixed(replayed.read_publish_s, 2) << " s for " << fixed(mb, 0) << " MB) |\n\n"
            << (lost == 0 ? "PASS" : "MISS") << " messages lost: " << lost << " (target 0)\n"
            << (cpu_percent < kCpuTargetPercent ? "PASS" : "MISS") << " recorder CPU: "
            << fixed(cpu_percent, 1) << " % of one core (target < " << kCpuTargetPercent << " %)\n";
  return kExitOk;
}

}  // namespace flisp::apps

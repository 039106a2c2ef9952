// flisp bench transport|ugv|sim|uav|mission ...: the benchmarks of tests/bench/ and,
// for sim, uav and mission, apps/flisp/sim_bench.cc, uav_bench.cc, mission_bench.cc. Internal:
// `bench transport --role sink|raw-sink` runs that benchmark's child process.
#include <atomic>
#include <iostream>

#include "apps/flisp/commands.h"
#include "apps/flisp/compare_bench.h"
#include "apps/flisp/mission_bench.h"
#include "apps/flisp/number_option.h"
#include "apps/flisp/record_bench.h"
#include "apps/flisp/sim_bench.h"
#include "apps/flisp/signals.h"
#include "apps/flisp/uav_bench.h"
#include "tests/bench/transport_bench.h"
#include "tests/bench/ugv_bench.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp bench transport [--quick] [--messages N] [--domain N] [--depth N] [--run-inline]\n"
    "                             [--json FILE]\n"
    "       flisp bench ugv [--frames N]\n"
    "       flisp bench sim [--frames N] [--world FILE]\n"
    "       flisp bench uav [--frames N]\n"
    "       flisp bench mission [--world FILE] [--duration S] [--domain N] [--quick]\n"
    "       flisp bench record [--seconds N] [--domain N]\n"
    "       flisp bench compare [--quick] [--out DIR] ...: FLISP vs grid A* and Informed RRT*; --help\n"
    "benchmarks:\n"
    "  transport   PointCloud latency and throughput, 1 KiB and 1 MiB, at 10 Hz, 20 Hz and\n"
    "              the highest sustainable rate: component to component in one process,\n"
    "              process to process through the framework, and raw Fast DDS with the\n"
    "              framework's settings (baseline). Prints a Markdown table and PASS/MISS\n"
    "              per target; exits 0 when the run completed, whatever the targets.\n"
    "options:\n"
    "  --quick       short run for CI (< 30 s): 10 messages a step, coarse rate ladder\n"
    "  --messages N  messages per fixed-rate step (default 200, quick 10)\n"
    "  --domain N    DDS domain of the benchmark (default 90)\n"
    "  --depth N     history and input-queue depth of the measured port, all cases (default 4)\n"
    "  --run-inline  the framework sinks' input runs inline (QoS run_inline): the handler on\n"
    "                the delivering thread when the sink is idle, no wake-up of its own thread\n"
    "  --json FILE   also write the results as JSON\n"
    "  ugv         the FLISP UGV planner on one thread over 8 synthetic OS1-64 scans\n"
    "              (64 x 1024: straight, yawed, bends, people, water holes): per-stage and\n"
    "              total median, p99 and max, per-scenario times and statuses, peak RSS and\n"
    "              heap growth; PASS/MISS for median <= 0.5 ms, p99 <= 2 ms, no growth.\n"
    "options:\n"
    "  --frames N    frames measured after 500 warm-up frames (default 10000)\n"
    "  sim         the simulated OS1-64 (Embree ray caster, sensor model, organized cloud) on\n"
    "              one thread: 64 x 1024 sweeps along a world's tunnel (default the 1.2 km\n"
    "              config/worlds/field_site.yaml); frames/s, rays/s, build times, p50/p99;\n"
    "              PASS/MISS for >= 20 frames/s. `flisp bench sim --help` for its options.\n"
    "  uav         the FLISP UAV planner on one thread over simulated OS1-64 sweeps of six\n"
    "              worlds (straight, people, turns, the sluice gate both ways) with the UGV\n"
    "              planner's path: cycle median, p99, max, per stage and per scenario;\n"
    "              PASS/MISS for a median <= 0.1 ms. `flisp bench uav --help` for its options.\n"
    "  record      `flisp record --compression lz4` on OS1-64 clouds at 10 Hz and IMU at\n"
    "              100 Hz: messages lost, recorder CPU (PASS/MISS for 0 lost and < 20 % of a\n"
    "              core), then replay throughput in MB/s. `flisp bench record --help`.\n";

int ugv_bench(const Args& args) {
  bench::UgvBenchOptions options;
  for (std::size_t i = 1; i < args.size(); ++i) {
    uint64_t number = 0;
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kUsage;
      return kExitOk;
    } else if (args[i] == "--frames" && i + 1 < args.size()) {
      if (!parse_number(args[++i], 100'000'000, number) || number < 1) {
        std::cerr << "flisp bench: --frames '" << args[i] << "' must be an integer 1..100000000\n";
        return kExitUsage;
      }
      options.frames = number;
    } else {
      std::cerr << "flisp bench: unexpected argument '" << args[i] << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }
  StopSignals signals;
  std::atomic<bool> stop{false};
  signals.on_signal([&stop](int) { stop = true; });
  options.cancelled = [&stop] { return stop.load(); };
  if (!bench::run_ugv_bench(options, std::cout)) {
    std::cerr << "flisp bench: interrupted\n";
    return 128 + 2;
  }
  return kExitOk;
}

}  // namespace

int bench_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  if (args[0] == "ugv") return ugv_bench(args);
  if (args[0] == "sim") return sim_bench(args);
  if (args[0] == "uav") return uav_bench(args);
  if (args[0] == "mission") return mission_bench(args);
  if (args[0] == "record") return record_bench(args);
  if (args[0] == "compare") return compare_bench(args);
  if (args[0] != "transport") {
    std::cerr << "flisp bench: unknown benchmark '" << args[0] << "'; known: transport, ugv, sim, uav, mission, record\n\n"
              << kUsage;
    return kExitUsage;
  }
  bench::TransportBenchOptions options;
  std::string role;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    uint64_t number = 0;
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    } else if (arg == "--quick") {
      options.quick = true;
    } else if (arg == "--messages" && has_value) {
      if (!parse_number(args[++i], 1'000'000, number) || number < 2) {
        std::cerr << "flisp bench: --messages '" << args[i] << "' must be an integer 2..1000000\n";
        return kExitUsage;
      }
      options.messages = number;
    } else if (arg == "--domain" && has_value) {
      if (!parse_number(args[++i], 232, number)) {
        std::cerr << "flisp bench: --domain '" << args[i] << "' must be an integer 0..232\n";
        return kExitUsage;
      }
      options.domain_id = static_cast<uint32_t>(number);
    } else if (arg == "--depth" && has_value) {
      if (!parse_number(args[++i], 1000, number) || number < 1) {
        std::cerr << "flisp bench: --depth '" << args[i] << "' must be an integer 1..1000\n";
        return kExitUsage;
      }
      options.depth = static_cast<uint32_t>(number);
    } else if (arg == "--run-inline") {
      options.run_inline = true;
    } else if (arg == "--json" && has_value) {
      options.json_file = args[++i];
    } else if (arg == "--role" && has_value) {
      role = args[++i];
    } else {
      std::cerr << "flisp bench: unexpected argument '" << arg << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }

  StopSignals signals;  // before any thread starts, so all threads inherit the mask
  std::atomic<bool> stop{false};
  signals.on_signal([&stop](int) { stop = true; });
  const auto cancelled = [&stop] { return stop.load(); };

  if (role == "sink" || role == "raw-sink") {
    return bench::run_transport_sink(
        role == "sink" ? bench::SinkKind::kFramework : bench::SinkKind::kRawDds, options.domain_id,
        options.depth, options.run_inline, cancelled);
  }
  if (!role.empty()) {
    std::cerr << "flisp bench: unknown --role '" << role << "' (sink, raw-sink)\n";
    return kExitUsage;
  }
  options.self_command = {"/proc/self/exe", "bench", "transport"};
  options.cancelled = cancelled;
  try {
    bench::run_transport_bench(options, std::cout);
  } catch (const std::exception& error) {
    std::cout.flush();
    if (stop) {
      std::cerr << "flisp bench: interrupted\n";
      return 128 + 2;
    }
    throw;
  }
  return kExitOk;
}

}  // namespace flisp::apps

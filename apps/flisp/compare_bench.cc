#include "apps/flisp/compare_bench.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "apps/flisp/number_option.h"
#include "apps/flisp/signals.h"
#include "tests/bench/compare_output.h"
#include "tests/bench/compare_run.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp bench compare [--quick] [--out DIR] [--trials N] [--tunnel-trials N]\n"
    "                           [--spacing M] [--tunnel-to M] [--rrt-budget S]\n"
    "  FLISP's UGV planner, grid A* (Method III) and Informed RRT* (Method II) on the same\n"
    "  simulated OS1-64 frames, one thread, one process; the UAV planner on FLISP's path.\n"
    "  Table I: the paper's nine scenarios (world files of config/worlds/, mapping in\n"
    "  docs/benchmarks.md), N frames each from different poses and seeds. Table III: frames\n"
    "  every M metres along the 1.2 km tunnel's true path (field_site.yaml), planned by all\n"
    "  three. Localization is the simulator's ground truth. Prints the report (the paper's\n"
    "  figures beside ours, speed-ups, lateral error, clearance, goals with PASS/MISS) and\n"
    "  writes report.md, report.json and PNG plots into DIR.\n"
    "options:\n"
    "  --quick            CI smoke run (< 2 min): 3 frames a scenario, one tunnel trial over\n"
    "                     the first 150 m every 25 m\n"
    "  --out DIR          output folder (default compare-results; created when missing)\n"
    "  --trials N         frames per Table I scenario (default 100)\n"
    "  --tunnel-trials N  drives along the tunnel (default 5)\n"
    "  --spacing M        metres between the tunnel's planned frames (default 10)\n"
    "  --tunnel-to M      last station of the drive (default 1185, short of the terminal gate)\n"
    "  --rrt-budget S     Informed RRT*'s max planning time per frame (default 8 s, Table II)\n"
    "  World files from the working directory or $FLISP_SOURCE_DIR.\n";

bool parse_metres(const std::string& text, double low, double high, double& value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !(v >= low && v <= high)) return false;
    value = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string source_dir() {
  if (std::ifstream("config/worlds/straight.yaml").good()) return ".";
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  return source != nullptr ? source : ".";
}

}  // namespace

int compare_bench(const Args& args) {
  bench::CompareOptions options;
  std::string out = "compare-results";
  std::string command = "flisp bench compare";
  bool trials_given = false, tunnel_trials_given = false, spacing_given = false, to_given = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    uint64_t number = 0;
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (arg != "--out") command += " " + arg + (has_value && arg != "--quick" ? " " + args[i + 1] : "");
    if (arg == "--quick") {
      options.quick = true;
    } else if (arg == "--out" && has_value) {
      out = args[++i];
    } else if ((arg == "--trials" || arg == "--tunnel-trials") && has_value) {
      if (!parse_number(args[++i], 100000, number) || number < 1) {
        std::cerr << "flisp bench compare: " << arg << " '" << args[i] << "' must be an integer 1..100000\n";
        return kExitUsage;
      }
      (arg == "--trials" ? options.table1_trials : options.tunnel_trials) = static_cast<int>(number);
      (arg == "--trials" ? trials_given : tunnel_trials_given) = true;
    } else if (arg == "--spacing" && has_value) {
      if (!parse_metres(args[++i], 0.5, 1000.0, options.tunnel_spacing_m)) {
        std::cerr << "flisp bench compare: --spacing '" << args[i] << "' must be 0.5..1000 m\n";
        return kExitUsage;
      }
      spacing_given = true;
    } else if (arg == "--tunnel-to" && has_value) {
      if (!parse_metres(args[++i], 10.0, 1200.0, options.tunnel_to_m)) {
        std::cerr << "flisp bench compare: --tunnel-to '" << args[i] << "' must be 10..1200 m\n";
        return kExitUsage;
      }
      to_given = true;
    } else if (arg == "--rrt-budget" && has_value) {
      if (!parse_metres(args[++i], 0.01, 600.0, options.rrt_budget_s)) {
        std::cerr << "flisp bench compare: --rrt-budget '" << args[i] << "' must be 0.01..600 s\n";
        return kExitUsage;
      }
    } else {
      std::cerr << "flisp bench compare: unexpected argument '" << arg << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }
  if (options.quick) {  // the quick defaults, unless given
    if (!trials_given) options.table1_trials = 3;
    if (!tunnel_trials_given) options.tunnel_trials = 1;
    if (!spacing_given) options.tunnel_spacing_m = 25.0;
    if (!to_given) options.tunnel_to_m = 150.0;
  }
  options.source_dir = source_dir();
  options.progress = &std::cerr;
  StopSignals signals;
  std::atomic<bool> stop{false};
  signals.on_signal([&stop](int) { stop = true; });
  options.cancelled = [&stop] { return stop.load(); };
  try {
    const bench::CompareResults results = bench::run_compare(options);
    if (!results.complete) {
      std::cerr << "flisp bench compare: interrupted\n";
      return 128 + 2;
    }
    const bench::CompareOutput written = bench::write_compare_output(results, out, command);
    std::size_t frames = results.tunnel.frames.size();
    for (const auto& s : results.scenarios) frames += s.frames.size();
    std::cout << written.markdown << "\nbench compare: complete, " << results.scenarios.size() << " scenarios, "
              << bench::kPlannerCount << " planners, " << frames << " frames, " << written.files.size()
              << " files in " << out << "\n";
  } catch (const std::exception& error) {
    std::cerr << "flisp bench compare: " << error.what() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace flisp::apps

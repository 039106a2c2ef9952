#include "apps/flisp/mission_bench.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "apps/flisp/number_option.h"
#include "core/json_reader.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp bench mission [--world FILE] [--duration S] [--domain N] [--quick]\n"
    "  The closed-loop mission (config/missions/tunnel.yaml, all components in one process)\n"
    "  run twice for the same simulated time, each in a `flisp run` child: as fast as the\n"
    "  machine goes (the headroom over real time) and at real-time pace (does it keep up\n"
    "  with the 10 Hz LiDAR?). Prints pace, LiDAR frames planned per second, planner\n"
    "  latencies, the process's CPU (every thread, from the kernel) and each component's\n"
    "  share (its executor threads, from flisp/health). PASS/MISS for keeping up in real\n"
    "  time; exits 0 when both runs completed, whatever the result.\n"
    "options:\n"
    "  --world FILE  world file (default config/worlds/field_site.yaml, the 1.2 km tunnel)\n"
    "  --duration S  simulated seconds per run (default 120, --quick 20)\n"
    "  --domain N    DDS domain of the runs (default 93)\n"
    "  --quick       20 s runs, for CI smoke tests\n"
    "  The mission and world files are found from the working directory or $FLISP_SOURCE_DIR.\n";

// LiDAR rate of the mission's sim/os1_lidar (config/missions/tunnel.yaml).
constexpr double kLidarHz = 10.0;

struct Options {
  std::string world = "config/worlds/field_site.yaml";
  uint64_t duration_s = 120;
  uint64_t domain = 93;
};

std::string source_file(const std::string& path) {
  if (std::ifstream(path).good() || path.empty() || path[0] == '/') return path;
  if (const char* source = std::getenv("FLISP_SOURCE_DIR")) {
    const std::string in_source = std::string(source) + "/" + path;
    if (std::ifstream(in_source).good()) return in_source;
  }
  return path;
}

struct ChildRun {
  int exit_status = -1;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< user + system time of the child, every thread
  core::JsonNode summary;
};

// Runs `flisp <args>` with its output in `log`, and reads the summary it wrote.
ChildRun run_child(const std::vector<std::string>& args, const std::string& log,
                   const std::string& summary_path) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> owned = args;
  for (std::string& arg : owned) argv.push_back(arg.data());
  argv.push_back(nullptr);

  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
  ChildRun run;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  run.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  std::ifstream in(summary_path);
  std::stringstream text;
  text << in.rdbuf();
  if (!text.str().empty()) run.summary = core::parse_json(text.str());
  return run;
}

bool parse_options(const Args& args, Options& options, int& exit_status) {
  bool quick = false;
  bool duration_given = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      exit_status = kExitOk;
      return false;
    } else if (arg == "--quick") {
      quick = true;
    } else if (arg == "--world" && has_value) {
      options.world = args[++i];
    } else if (arg == "--duration" && has_value) {
      if (!parse_number(args[++i], 100000, options.duration_s) || options.duration_s < 1) {
        std::cerr << "flisp bench mission: --duration '" << args[i]
                  << "' must be an integer 1..100000 (simulated seconds)\n";
        exit_status = kExitUsage;
        return false;
      }
      duration_given = true;
    } else if (arg == "--domain" && has_value) {
      if (!parse_number(args[++i], 232, options.domain)) {
        std::cerr << "flisp bench mission: --domain '" << args[i] << "' must be 0..232\n";
        exit_status = kExitUsage;
        return false;
      }
    } else {
      std::cerr << "flisp bench mission: unknown or incomplete option '" << arg << "'\n" << kUsage;
      exit_status = kExitUsage;
      return false;
    }
  }
  if (quick && !duration_given) options.duration_s = 20;
  return true;
}

double number_at(const core::JsonNode& summary, const std::string& path) {
  return summary.at(path).number;
}

void print_run_row(const char* name, const ChildRun& run) {
  const core::JsonNode& s = run.summary;
  const double sim_s = number_at(s, "duration.sim_s");
  const double wall_s = number_at(s, "duration.wall_s");
  std::printf("| %s | %.1f | %.1f | %.2fx | %.1f | %.2f / %.2f ms | %.2f / %.2f ms | %.2f | %.2f |\n",
              name, sim_s, wall_s, number_at(s, "real_time.pace"),
              number_at(s, "planners.ugv.cycles") / wall_s,
              1e3 * number_at(s, "planners.ugv.latency_s.median"),
              1e3 * number_at(s, "planners.ugv.latency_s.p99"),
              1e3 * number_at(s, "planners.uav.latency_s.median"),
              1e3 * number_at(s, "planners.uav.latency_s.p99"), run.cpu_s / run.wall_s,
              number_at(s, "cpu.total_mean"));
}

}  // namespace

int mission_bench(const Args& args) {
  Options options;
  int exit_status = kExitOk;
  if (!parse_options(args, options, exit_status)) return exit_status;
  const std::string mission = source_file("config/missions/tunnel.yaml");
  const std::string world = source_file(options.world);
  for (const std::string& file : {mission, world}) {
    if (!std::ifstream(file).good()) {
      std::cerr << "flisp bench mission: cannot read '" << file
                << "' (run from the repository root or set $FLISP_SOURCE_DIR)\n";
      return kExitFailure;
    }
  }
  char dir_template[] = "/tmp/flisp-bench-mission-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) {
    std::cerr << "flisp bench mission: cannot create a folder in /tmp\n";
    return kExitFailure;
  }
  const std::string dir = dir_template;
  std::cout << "bench mission: " << world << ", " << options.duration_s
            << " s of simulated time per run, " << std::thread::hardware_concurrency()
            << " hardware threads; logs and summaries in " << dir << "\n";

  ChildRun runs[2];
  const char* names[2] = {"fast", "realtime"};
  for (int r = 0; r < 2; ++r) {
    const std::string summary = dir + "/" + names[r] + ".json";
    std::vector<std::string> child{"run", mission, "--world", world, "--duration",
                                   std::to_string(options.duration_s), "--domain",
                                   std::to_string(options.domain), "--summary", summary,
                                   "--pace", names[r]};
    std::cout << "  running flisp " << child[0] << " ... --pace " << names[r] << std::flush;
    runs[r] = run_child(child, dir + "/" + names[r] + ".log", summary);
    std::cout << ": exit " << runs[r].exit_status << " after " << runs[r].wall_s << " s\n";
    // 0: reached the end of the tunnel; 81: ran for --duration (mission/monitor).
    if ((runs[r].exit_status != 0 && runs[r].exit_status != 81) ||
        runs[r].summary.kind != core::JsonNode::Kind::kObject) {
      std::cerr << "flisp bench mission: the " << names[r] << " run failed (exit "
                << runs[r].exit_status << "); see " << dir << "/" << names[r] << ".log\n";
      return kExitFailure;
    }
  }

  std::cout << "\n| run | sim s | wall s | pace | LiDAR frames planned per wall s | UGV planner "
               "median / p99 | UAV planner median / p99 | process CPU, cores | components' "
               "executors, cores |\n|---|---|---|---|---|---|---|---|---|\n";
  print_run_row("as fast as it goes", runs[0]);
  print_run_row("real-time pace", runs[1]);

  std::cout << "\nCPU share per component at real-time pace (executor thread CPU per wall "
               "second, 1.0 = one core; threads a component starts itself, such as the "
               "lidar's second ray-cast thread, and DDS's own count only in the process "
               "figure):\n\n| component | mean | max |\n|---|---|---|\n";
  for (const core::JsonNode& component : runs[1].summary.at("cpu.components").elements) {
    std::printf("| %s | %.3f | %.3f |\n", component.at("name").text.c_str(),
                component.at("mean").number, component.at("max").number);
  }

  const core::JsonNode& realtime = runs[1].summary;
  const double sim_s = number_at(realtime, "duration.sim_s");
  const double cycles = number_at(realtime, "planners.ugv.cycles");
  // Keeping up: the clock kept real-time pace and the UGV planner planned (nearly)
  // every LiDAR frame of the run.
  const bool kept_up = realtime.at("real_time.kept_up").boolean && cycles >= 0.98 * kLidarHz * sim_s;
  std::printf("\nkeeps up with the %.0f Hz LiDAR in real time: %s (pace %.3f, %.0f of %.0f frames "
              "planned); headroom: as fast as it goes the mission ran %.2fx real time using "
              "%.2f cores\n",
              kLidarHz, kept_up ? "PASS" : "MISS", number_at(realtime, "real_time.pace"), cycles,
              kLidarHz * sim_s, number_at(runs[0].summary, "real_time.pace"),
              runs[0].cpu_s / runs[0].wall_s);
  std::cout << "bench mission: complete\n";
  return kExitOk;
}

}  // namespace flisp::apps

// flisp launch DEPLOYMENT [--host NAME]: starts the processes of a deployment as
// children `flisp run DEPLOYMENT --process NAME` and supervises them (prefixed
// output, restarts with backoff, finished processes left done, orderly shutdown). The work is done by
// core/supervisor/process_supervisor.h; this file turns a deployment and a
// command line into its ChildSpecs and options. See docs/launch.md.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "apps/flisp/commands.h"
#include "apps/flisp/signals.h"
#include "core/component.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "core/supervisor/process_supervisor.h"
#include "core/supervisor/shm_leftovers.h"

namespace flisp::apps {

namespace {

constexpr const char* kUsage =
    "usage: flisp launch DEPLOYMENT [--host NAME] [--max-restarts N] [--no-restart]\n"
    "                               [--stop-on-finish] [--stop-timeout SECONDS]\n"
    "                               [--ARGUMENT VALUE]...\n";

constexpr const char* kHelp =
    "\n"
    "Checks the deployment, then starts each of its processes (or those of one host) as\n"
    "a child `flisp run DEPLOYMENT --process NAME` and supervises them until SIGINT,\n"
    "SIGTERM or SIGHUP, or until they have finished. Every line a process prints (stdout\n"
    "and stderr) is written to standard output prefixed with \"[NAME] \"; launch's own\n"
    "lines start with \"[launch] \".\n"
    "\n"
    "options:\n"
    "  --host NAME            start only the processes placed on host NAME (default: all)\n"
    "  --max-restarts N       restart each process at most N times; when one exits once\n"
    "                         more, stop all and exit 1 (default: unlimited)\n"
    "  --no-restart           never restart: the first process to exit without finishing\n"
    "                         stops all and launch exits 1 (same as --max-restarts 0)\n"
    "  --stop-on-finish       when one process finishes, stop the others and exit with\n"
    "                         its status (default: wait until every process finished)\n"
    "  --stop-timeout SECONDS time processes get to exit after SIGTERM before SIGKILL\n"
    "                         (default: 10)\n"
    "  --ARGUMENT VALUE       set one of the deployment's arguments (its `arguments:`\n"
    "                         section; --CHOICE alone selects a choice); passed on to\n"
    "                         every process (docs/deployment.md)\n"
    "  -h, --help             show this help\n"
    "\n"
    "Finish: a process that exits with status 0 or 80..99 has finished (a component\n"
    "ended it, or it was stopped from outside): it is done and never restarted. Once\n"
    "every process has finished, launch exits with the first non-zero of their statuses\n"
    "(0 if all were 0).\n"
    "\n"
    "Restarts: a process that exits otherwise while launch is not stopping (another\n"
    "status, 70 for a failed component, or killed by a signal) is restarted after 0.5 s,\n"
    "then 1 s, 2 s, ... at most 10 s for consecutive failures; the delay starts again at\n"
    "0.5 s once a process stayed up 30 s. Each restart is printed with its reason.\n"
    "\n"
    "Shutdown: the first SIGINT/SIGTERM/SIGHUP sends SIGTERM to every process, then\n"
    "SIGKILL to those still running after the stop timeout; a second signal kills at\n"
    "once. When all are reaped, Fast DDS shared-memory files in /dev/shm that no live\n"
    "process uses are removed (`fastdds shm clean` when installed, then launch's own\n"
    "check). Processes get SIGTERM if launch itself dies (PR_SET_PDEATHSIG).\n"
    "\n"
    "Exit status: 0 after a requested shutdown; the finish status (0, 80..99) when the\n"
    "processes finished; 1 if the deployment is invalid, a process could not be started\n"
    "or exceeded its restarts; 2 on a bad command line.\n"
    "Details: docs/launch.md.\n";

struct LaunchOptions {
  std::string file;
  std::optional<std::string> host;
  std::optional<int> max_restarts;
  bool no_restart = false;
  bool stop_on_finish = false;
  double stop_timeout_s = 10.0;
  std::vector<std::string> argument_options;  ///< --NAME VALUE for the deployment's arguments
};

std::optional<int> parse_count(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || value < 0) return std::nullopt;
  return value;
}

std::optional<double> parse_seconds(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value) || value < 0.0) {
    return std::nullopt;
  }
  return value;
}

/// Parses the arguments; on a problem prints it and returns the exit status.
std::optional<int> parse_arguments(const Args& args, LaunchOptions* options) {
  auto usage_error = [](const std::string& message) {
    std::cerr << "flisp launch: " << message << "\n" << kUsage;
    return std::optional<int>(kExitUsage);
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage << kHelp;
      return kExitOk;
    } else if (arg == "--host" || arg == "--max-restarts" || arg == "--stop-timeout") {
      if (!has_value) return usage_error(arg + " needs a value");
      const std::string& value = args[++i];
      if (arg == "--host") {
        options->host = value;
      } else if (arg == "--max-restarts") {
        options->max_restarts = parse_count(value);
        if (!options->max_restarts) {
          return usage_error("--max-restarts '" + value + "' is not a whole number >= 0");
        }
      } else {
        const std::optional<double> seconds = parse_seconds(value);
        if (!seconds) {
          return usage_error("--stop-timeout '" + value + "' is not a number of seconds >= 0");
        }
        options->stop_timeout_s = *seconds;
      }
    } else if (arg == "--no-restart") {
      options->no_restart = true;
    } else if (arg == "--stop-on-finish") {
      options->stop_on_finish = true;
    } else if (options->file.empty() && arg.rfind("-", 0) != 0) {
      options->file = arg;
    } else if (!options->file.empty()) {
      options->argument_options.push_back(arg);  // the deployment's arguments judge these
    } else {
      return usage_error("unexpected argument '" + arg + "'");
    }
  }
  if (options->file.empty()) return usage_error("missing DEPLOYMENT");
  if (options->no_restart && options->max_restarts && *options->max_restarts != 0) {
    return usage_error("--no-restart contradicts --max-restarts " +
                       std::to_string(*options->max_restarts));
  }
  if (options->no_restart) options->max_restarts = 0;
  return std::nullopt;
}

std::string join(const std::vector<std::string>& parts) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : ", ") + part;
  return text;
}

std::string this_program() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string("flisp");
}

std::string describe_exit_status(int status) {
  switch (status) {
    case kExitFailure:
      return "error";
    case kExitUsage:
      return "bad command line";
    case core::runtime::kExitComponentFailed:
      return "component failed";
    default:
      return status >= core::kFirstFailedFinishStatus && status <= core::kLastFailedFinishStatus
                 ? "ended by a component, failed"
                 : "";
  }
}

void emit(const std::string& lines) { std::cout << lines << std::flush; }

void remove_leftovers(const std::string& after) {
  const core::supervisor::ShmCleanupReport report = core::supervisor::remove_unused_dds_shm_files();
  if (!report.removed.empty()) {
    emit("[launch] removed " + std::to_string(report.removed.size()) +
         " unused Fast DDS shared-memory files " + after + "\n");
  }
  for (const std::string& error : report.errors) {
    emit("[launch] cannot remove /dev/shm/" + error + "\n");
  }
}

}  // namespace

int launch_command(const Args& args) {
  LaunchOptions options;
  if (const std::optional<int> status = parse_arguments(args, &options)) return *status;

  // Stop requests that arrive before the supervisor exists are remembered here;
  // declared before StopSignals so that its thread never sees them destroyed.
  std::mutex stop_mutex;
  core::supervisor::ProcessSupervisor* supervised = nullptr;
  bool stop_early = false;
  StopSignals signals;  // before any thread starts, so all threads inherit the mask
  signals.on_signal([&](int) {
    std::lock_guard<std::mutex> lock(stop_mutex);
    if (supervised != nullptr) {
      supervised->request_stop();
    } else {
      stop_early = true;
    }
  });

  const core::Deployment deployment = core::load_deployment(options.file, options.argument_options);
  std::vector<std::string> host_names;
  for (const core::HostSpec& host : deployment.hosts) host_names.push_back(host.name);
  if (options.host && deployment.find_host(*options.host) == nullptr) {
    std::cerr << "flisp launch: '" << *options.host << "' is not a host of deployment '"
              << deployment.name << "'; hosts: " << join(host_names) << "\n";
    return kExitUsage;
  }
  const core::DeploymentCheckReport check = core::check_deployment(deployment);
  if (!check.ok()) {
    std::cerr << check.brief_report() << "flisp launch: nothing started\n";
    return kExitFailure;
  }

  const std::string program = this_program();
  std::vector<core::supervisor::ChildSpec> children;
  std::vector<std::string> names;
  for (const core::ProcessSpec& process : deployment.processes) {
    if (options.host && process.host != *options.host) continue;
    std::vector<std::string> argv{program, "run", options.file, "--process", process.name};
    // Every process reads the file with the same argument values.
    argv.insert(argv.end(), options.argument_options.begin(), options.argument_options.end());
    children.push_back({process.name, argv, "/proc/self/exe", process.ends_launch});
    names.push_back(process.name);
  }
  const std::string where = options.host ? "host '" + *options.host + "'" : "all hosts";
  if (children.empty()) {
    std::cerr << "flisp launch: deployment '" << deployment.name << "' places no process on "
              << where << "\n";
    return kExitFailure;
  }

  core::supervisor::SupervisorOptions supervision;
  supervision.max_restarts = options.max_restarts;
  supervision.stop_timeout_s = options.stop_timeout_s;
  supervision.output = emit;
  supervision.describe_exit_status = describe_exit_status;
  supervision.after_unexpected_exit = [](const std::string& name, pid_t) {
    remove_leftovers("after '" + name + "' exited");
  };
  supervision.is_finish_status = core::is_finish_status;
  supervision.stop_all_when_one_finishes = options.stop_on_finish;
  core::supervisor::ProcessSupervisor supervisor(std::move(children), std::move(supervision));

  emit("[launch] deployment '" + deployment.name + "' (" + options.file + ", domain " +
       std::to_string(deployment.domain_id) + "), " + where + ": " + join(names) + "\n");
  {
    std::lock_guard<std::mutex> lock(stop_mutex);
    supervised = &supervisor;
    if (stop_early) supervisor.request_stop();
  }
  const core::supervisor::SupervisorResult result = supervisor.run();
  {
    std::lock_guard<std::mutex> lock(stop_mutex);
    supervised = nullptr;
  }
  remove_leftovers("after shutdown");
  if (!result.ok()) {
    emit("[launch] failed: " + result.message + "\n");
    return kExitFailure;
  }
  if (result.status == core::supervisor::SupervisorResult::Status::kFinished) {
    emit("[launch] " + result.message + "; launch exits with status " +
         std::to_string(result.finish_status) + "\n");
    return result.finish_status;
  }
  emit("[launch] all processes stopped\n");
  return kExitOk;
}

}  // namespace flisp::apps

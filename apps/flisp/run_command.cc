// flisp run DEPLOYMENT [--process NAME] [--ARGUMENT VALUE]...: runs one process
// until SIGINT/SIGTERM or until a component ends it (request_shutdown), and
// exits with the status that component gave.
#include <signal.h>

#include <iostream>
#include <thread>

#include "apps/flisp/commands.h"
#include "apps/flisp/signals.h"
#include "core/deployment.h"
#include "core/runtime/process.h"

namespace flisp::apps {

constexpr const char* kUsage = "usage: flisp run DEPLOYMENT [--process NAME] [--ARGUMENT VALUE]...\n";

int run_command(const Args& args) {
  std::string file;
  std::string process_name;
  std::vector<std::string> argument_options;  // judged by the deployment's arguments
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--process" && i + 1 < args.size()) {
      process_name = args[++i];
    } else if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kUsage
                << "Runs one process of the deployment (--process may be left out when it has\n"
                   "only one) until SIGINT or SIGTERM (exit 0), or until one of its components\n"
                   "ends it (exit with the status it gave: 0 done, 80..99 done but failed), then\n"
                   "stops its components in order and deletes its DDS participant. Exits 70\n"
                   "when a component's handler threw. --ARGUMENT VALUE sets one of the\n"
                   "deployment's arguments (docs/deployment.md); with DEPLOYMENT given, --help\n"
                   "lists them.\n";
      if (!file.empty()) std::cout << "\narguments of " << file << ":\n"
                                   << core::describe_arguments(core::load_deployment(file).arguments);
      return kExitOk;
    } else if (file.empty() && args[i].rfind("--", 0) != 0) {
      file = args[i];
    } else if (!file.empty()) {
      argument_options.push_back(args[i]);
    } else {
      std::cerr << "flisp run: unexpected argument '" << args[i] << "'\n" << kUsage;
      return kExitUsage;
    }
  }
  if (file.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  StopSignals signals;  // before any thread starts, so all threads inherit the mask
  const core::Deployment deployment = core::load_deployment(file, argument_options);
  if (process_name.empty()) {
    if (deployment.processes.size() != 1) {
      std::cerr << "flisp run: deployment '" << deployment.name << "' has "
                << deployment.processes.size() << " processes; name one with --process:";
      for (const core::ProcessSpec& process : deployment.processes) std::cerr << " " << process.name;
      std::cerr << " (or start them all with flisp launch)\n";
      return kExitUsage;
    }
    process_name = deployment.processes.front().name;
  }
  core::runtime::Process process(deployment, process_name);
  // The signal thread outlives `process` (declared after `signals`): a second
  // SIGINT/SIGTERM while the participant is deleted, or just after, must not
  // reach a Process being destroyed. Detached before ~Process, also when
  // start() throws; on_signal() waits for a handler call in progress.
  struct DetachHandler {
    StopSignals& signals;
    ~DetachHandler() { signals.on_signal(nullptr); }
  } detach{signals};
  signals.on_signal([&process](int) { process.request_stop(); });
  process.start();
  const int status = process.wait();
  process.stop();
  return status;
}

}  // namespace flisp::apps

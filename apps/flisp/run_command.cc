// flisp run DEPLOYMENT --process NAME: runs one process until SIGINT/SIGTERM.
#include <signal.h>

#include <iostream>
#include <thread>

#include "apps/flisp/commands.h"
#include "apps/flisp/signals.h"
#include "core/deployment.h"
#include "core/runtime/process.h"

namespace flisp::apps {

int run_command(const Args& args) {
  std::string file;
  std::string process_name;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--process" && i + 1 < args.size()) {
      process_name = args[++i];
    } else if (args[i] == "--help" || args[i] == "-h") {
      std::cout << "usage: flisp run DEPLOYMENT --process NAME\n"
                   "Runs one process of the deployment until SIGINT or SIGTERM, then deletes its\n"
                   "DDS participant. Exits 70 when a component's handler threw.\n";
      return kExitOk;
    } else if (file.empty() && args[i].rfind("--", 0) != 0) {
      file = args[i];
    } else {
      std::cerr << "flisp run: unexpected argument '" << args[i] << "'\n";
      return kExitUsage;
    }
  }
  if (file.empty() || process_name.empty()) {
    std::cerr << "usage: flisp run DEPLOYMENT --process NAME\n";
    return kExitUsage;
  }
  StopSignals signals;  // before any thread starts, so all threads inherit the mask
  const core::Deployment deployment = core::load_deployment(file);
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

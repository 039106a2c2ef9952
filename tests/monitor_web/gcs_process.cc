// monitor_web_gcs_process DEPLOYMENT PROCESS: runs one process of a deployment
// file, as `flisp run --process` does, with only the monitor/web component
// linked (so the component test needs not build every component for the
// `flisp` program). SIGTERM or SIGINT stops it; SIGKILL is the test's crash.
#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <exception>
#include <thread>

#include "core/deployment.h"
#include "core/runtime/process.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: monitor_web_gcs_process DEPLOYMENT PROCESS\n");
    return 2;
  }
  // Blocked before any thread starts, so only the waiting thread takes them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  try {
    const flisp::core::Deployment deployment = flisp::core::load_deployment(argv[1]);
    flisp::core::runtime::Process process(deployment, argv[2]);
    std::thread waiter([&] {
      int signal_number = 0;
      sigwait(&stop_signals, &signal_number);
      process.request_stop();
    });
    waiter.detach();  // the process ends without it once stopped otherwise
    process.start();
    const int status = process.wait();
    process.stop();
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monitor_web_gcs_process: %s\n", e.what());
    return 1;
  }
}

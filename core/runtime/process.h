// A process of a deployment: loads its components, connects their ports (in
// process directly, to other processes over Fast DDS), drives their timers and
// clock, and publishes their health.
//
//   Deployment deployment = load_deployment("config/deployments/demo.yaml");
//   Process process(deployment, "producer");   // throws ConfigError
//   process.start();
//   const int status = process.wait();          // a signal's request_stop(), a
//                                               // component's request_shutdown()
//   process.stop();                             // or a failure
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/deployment.h"

namespace flisp::core::runtime {

/// Exit status of a process whose component failed (a handler threw).
constexpr int kExitComponentFailed = 70;

class Process {
 public:
  /// Loads the components of `process_name`; throws ConfigError on bad config
  /// (unknown process or component type, bad parameters, port type clashes).
  Process(const Deployment& deployment, const std::string& process_name);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  void start();
  /// Stops timers and components (each gets no message after its stop()), then
  /// deletes every DDS entity, also when never started. Called by ~Process.
  void stop();
  /// Thread-safe; makes wait() return.
  void request_stop();
  /// Blocks until request_stop(), a component's request_shutdown() or a
  /// component failure. Returns kExitComponentFailed when a component failed,
  /// else the exit status of the first request_shutdown(), else 0.
  int wait();

  /// In lock-step mode, the last step acknowledged (tests).
  uint64_t acknowledged_step() const;
  /// Estimated clock offset of every other process heard from (its clock minus
  /// ours, s), by "process 'NAME' on host 'HOST' (pid N)"; a skew beyond
  /// 0.5 s is logged as a warning when it appears (docs/faults.md).
  std::map<std::string, double> clock_skews() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::core::runtime

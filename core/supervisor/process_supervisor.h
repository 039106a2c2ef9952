// Starts child processes, prefixes and forwards what they print, restarts the
// ones that exit with exponential backoff, and stops them all on request
// (SIGTERM, then SIGKILL after a timeout). Plain POSIX, no DDS: `flisp launch`
// gives it `flisp run DEPLOYMENT --process NAME` command lines, tests give it
// `/bin/sh -c '...'`. Behaviour and options: docs/launch.md.
//
//   ProcessSupervisor supervisor({{"producer", {"/bin/sh", "-c", "echo hi; sleep 5"}}},
//                                SupervisorOptions{});
//   std::thread stopper([&] { ...; supervisor.request_stop(); });
//   const SupervisorResult result = supervisor.run();   // blocks until all are reaped
//   // prints "[producer] hi", "[launch] process 'producer' exited ...; restarting in 0.5 s"
//
// Children run in their own process group (signals go to the whole group) with
// stdin on /dev/null, an empty signal mask and PR_SET_PDEATHSIG(SIGTERM), so they
// die with the thread that called run() even if the supervisor is SIGKILLed.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flisp::core::supervisor {

/// Restart delays: initial_delay_s, doubled after each consecutive failure up to
/// max_delay_s; a child that stayed up at least reset_after_s starts again at
/// initial_delay_s.
struct BackoffPolicy {
  double initial_delay_s = 0.5;
  double max_delay_s = 10.0;
  double reset_after_s = 30.0;

  /// Empty when valid, else which field is wrong, its value and what is allowed.
  std::string problem() const;
};

/// Delay before restarting after `consecutive_failures` (>= 1) failures in a row:
/// min(initial_delay_s * 2^(consecutive_failures - 1), max_delay_s).
double backoff_delay_s(const BackoffPolicy& policy, int consecutive_failures);

/// Turns a byte stream into lines that each start with `prefix`. Partial lines
/// are held until their newline arrives, finish() or they reach max_line_bytes.
class LinePrefixer {
 public:
  static constexpr std::size_t kDefaultMaxLineBytes = 64 * 1024;

  explicit LinePrefixer(std::string prefix, std::size_t max_line_bytes = kDefaultMaxLineBytes);
  /// Consumes `size` bytes; returns the complete lines among them (and any held
  /// before), each prefixed and ending in '\n'; "" when no line is complete.
  std::string feed(const char* data, std::size_t size);
  std::string feed(const std::string& text) { return feed(text.data(), text.size()); }
  /// The held partial line, prefixed and with '\n' added; "" when none.
  std::string finish();

 private:
  std::string prefix_;
  std::size_t max_line_bytes_;
  std::string partial_;
};

/// One supervised child.
struct ChildSpec {
  std::string name;                  ///< unique; its lines are prefixed "[name] "
  std::vector<std::string> command;  ///< argv; command[0] is a path (no PATH search)
  /// If not empty, the file executed instead of command[0] (which stays argv[0]),
  /// e.g. "/proc/self/exe".
  std::string executable;
  /// When this child finishes, stop the others and end run() (as
  /// stop_all_when_one_finishes, for this child only).
  bool ends_run = false;
};

struct SupervisorOptions {
  BackoffPolicy backoff;
  /// Restarts allowed per child over the whole run; empty: unlimited, 0: none.
  /// Exceeding it stops every child and run() returns kRestartLimit.
  std::optional<int> max_restarts;
  /// After SIGTERM, how long children get before SIGKILL [s].
  double stop_timeout_s = 10.0;
  /// Prefix of the supervisor's own lines.
  std::string own_prefix = "[launch] ";
  /// Receives whole prefixed lines (children's and the supervisor's own) from the
  /// thread running run(). Default: written to standard output.
  std::function<void(const std::string&)> output;
  /// Extra words for an exit status, e.g. 70 -> "component failed" (may return "").
  std::function<std::string(int)> describe_exit_status;
  /// Called on the run() thread after a child has been reaped and before it is
  /// restarted (not during shutdown), e.g. to remove what the child left behind.
  std::function<void(const std::string& name, pid_t pid)> after_unexpected_exit;
  /// Exit statuses that mean a child finished its work: it is done, never
  /// restarted (and its exit is no restart for max_restarts). Empty: no status
  /// does; every exit is restarted.
  std::function<bool(int exit_status)> is_finish_status;
  /// When a child finishes: true stops the others and ends run() at once; false
  /// supervises the others on and ends run() once every child has finished.
  bool stop_all_when_one_finishes = false;

  /// Empty when valid, else which field is wrong, its value and what is allowed.
  std::string problem() const;
};

struct SupervisorResult {
  enum class Status {
    kStopped,       ///< request_stop() was called; every child was stopped and reaped
    kFinished,      ///< every child finished (or one did, with stop_all_when_one_finishes)
    kRestartLimit,  ///< a child exited once more than max_restarts allowed
    kStartFailed,   ///< a child could not be started (fork, pipe or exec failed)
  };
  Status status = Status::kStopped;
  std::string message;              ///< what happened, naming the child
  std::vector<std::string> killed;  ///< children that needed SIGKILL at shutdown
  /// kFinished: the first non-zero status a child finished with, else 0.
  int finish_status = 0;

  /// Stopped on request or finished (whatever the finish status): no supervision failure.
  bool ok() const { return status == Status::kStopped || status == Status::kFinished; }
};

/// "exited with status 70", "was killed by signal 9 (SIGKILL)": a waitpid() status.
std::string describe_wait_status(int wait_status);

class ProcessSupervisor {
 public:
  /// Throws std::invalid_argument when there are no children, a name is empty or
  /// repeated, a command is empty, or options.problem() is not empty.
  ProcessSupervisor(std::vector<ChildSpec> children, SupervisorOptions options);
  ~ProcessSupervisor();
  ProcessSupervisor(const ProcessSupervisor&) = delete;
  ProcessSupervisor& operator=(const ProcessSupervisor&) = delete;

  /// Starts every child, then supervises until request_stop(), the children's
  /// finish or a failure (see SupervisorResult::Status); returns once every
  /// child has been reaped.
  /// Call once. Children are tied (PR_SET_PDEATHSIG) to the calling thread, which
  /// must outlive them (run() returns only after reaping them all). An inherited
  /// SIG_IGN for SIGCHLD is reset to SIG_DFL, so that exit statuses can be read.
  /// Throws std::logic_error on a second call.
  SupervisorResult run();

  /// Asks run() to stop all children: SIGTERM to each process group, SIGKILL to
  /// those still running after stop_timeout_s. A second call kills at once.
  /// Thread-safe and async-signal-safe; may come before run().
  void request_stop();

 private:
  std::vector<ChildSpec> specs_;
  SupervisorOptions options_;
  std::atomic<int> stop_requests_{0};
  bool ran_ = false;
  int wake_read_fd_ = -1;  ///< request_stop() writes a byte to wake run()'s poll()
  int wake_write_fd_ = -1;
};

}  // namespace flisp::core::supervisor

#include "core/supervisor/process_supervisor.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace flisp::core::supervisor {

namespace {

using Clock = std::chrono::steady_clock;

/// Without a pidfd (kernels before 5.3) exits are noticed by polling this often.
constexpr std::chrono::milliseconds kReapPollPeriod{100};
constexpr std::size_t kReadChunkBytes = 64 * 1024;

std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << seconds << " s";
  return out.str();
}

const char* signal_name(int signal_number) {
  switch (signal_number) {
    case SIGHUP:
      return "SIGHUP";
    case SIGINT:
      return "SIGINT";
    case SIGQUIT:
      return "SIGQUIT";
    case SIGILL:
      return "SIGILL";
    case SIGTRAP:
      return "SIGTRAP";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGKILL:
      return "SIGKILL";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGSEGV:
      return "SIGSEGV";
    case SIGUSR2:
      return "SIGUSR2";
    case SIGPIPE:
      return "SIGPIPE";
    case SIGALRM:
      return "SIGALRM";
    case SIGTERM:
      return "SIGTERM";
    case SIGXCPU:
      return "SIGXCPU";
    case SIGXFSZ:
      return "SIGXFSZ";
    case SIGSYS:
      return "SIGSYS";
    default:
      return nullptr;
  }
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // nowhere left to write; keep supervising
    done += static_cast<std::size_t>(n);
  }
}

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

/// Signals the child's process group, or the child alone if it has none yet.
void signal_child(pid_t pid, int signal_number) {
  if (kill(-pid, signal_number) != 0) kill(pid, signal_number);
}

/// Child side of fork(): only async-signal-safe calls until exec.
[[noreturn]] void exec_child(pid_t parent, const char* executable, char* const* argv, int out_fd,
                             int err_fd, int exec_error_fd) {
  setpgid(0, 0);
  // The supervisor blocks SIGINT/SIGTERM in its threads and the mask survives
  // exec; children start with nothing blocked and default dispositions.
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  for (int signal_number = 1; signal_number < NSIG; ++signal_number) {
    if (signal_number != SIGKILL && signal_number != SIGSTOP) {
      sigaction(signal_number, &default_action, nullptr);
    }
  }
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(128 + SIGTERM);  // the supervisor died before prctl
  // Move the pipe ends above 2 first so that no dup2 below overwrites another.
  out_fd = fcntl(out_fd, F_DUPFD_CLOEXEC, 3);
  err_fd = fcntl(err_fd, F_DUPFD_CLOEXEC, 3);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out_fd < 0 || err_fd < 0 || null_fd < 0 || dup2(null_fd, STDIN_FILENO) < 0 ||
      dup2(out_fd, STDOUT_FILENO) < 0 || dup2(err_fd, STDERR_FILENO) < 0) {
    const int error = errno;
    [[maybe_unused]] const ssize_t n = write(exec_error_fd, &error, sizeof error);
    _exit(127);
  }
  execv(executable, argv);
  const int error = errno;
  [[maybe_unused]] const ssize_t n = write(exec_error_fd, &error, sizeof error);
  _exit(127);
}

struct Stream {
  int fd = -1;
  LinePrefixer prefixer{""};
};

struct Child {
  const ChildSpec* spec = nullptr;
  pid_t pid = -1;  ///< -1 when not running
  int pidfd = -1;  ///< readable once the child exits; -1 without pidfd_open
  Stream out;
  Stream err;
  Clock::time_point started_at;
  std::optional<Clock::time_point> restart_at;
  int restarts = 0;
  int consecutive_failures = 0;
  bool sigkilled = false;
  bool finished = false;  ///< exited with a finish status: done, not restarted
};

/// The state of one ProcessSupervisor::run().
class Supervision {
 public:
  Supervision(const std::vector<ChildSpec>& specs, const SupervisorOptions& options,
              const std::atomic<int>& stop_requests, int wake_fd)
      : options_(options), stop_requests_(stop_requests), wake_fd_(wake_fd) {
    for (const ChildSpec& spec : specs) {
      Child child{};
      child.spec = &spec;
      child.out.prefixer = LinePrefixer("[" + spec.name + "] ");
      child.err.prefixer = LinePrefixer("[" + spec.name + "] ");
      children_.push_back(std::move(child));
    }
  }

  ~Supervision() {
    // Only reached with children still running if something threw: kill them.
    for (Child& child : children_) {
      if (child.pid > 0) {
        signal_child(child.pid, SIGKILL);
        int status = 0;
        while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
        }
      }
      close_fds(child);
    }
  }

  SupervisorResult run() {
    // An inherited SIG_IGN for SIGCHLD would make the kernel reap children itself
    // and hide their exit statuses.
    struct sigaction child_action {};
    if (sigaction(SIGCHLD, nullptr, &child_action) == 0 && child_action.sa_handler == SIG_IGN) {
      signal(SIGCHLD, SIG_DFL);
    }
    handled_stop_requests_ = stop_requests_.load();
    if (handled_stop_requests_ > 0) {
      result_.message = "stop requested before start; nothing started";
      return result_;
    }
    for (Child& child : children_) {
      if (!start(child)) break;
    }
    while (!(stopping_ && running_count() == 0)) {
      wait_for_events();
      const int requests = stop_requests_.load();
      if (requests != handled_stop_requests_) {
        handled_stop_requests_ = requests;
        if (!stopping_) {
          result_.message = "stopped on request";
          begin_stop();
        } else if (!kill_sent_) {
          say("second stop request: killing the remaining processes now");
          kill_remaining("");
        }
      }
      reap();
      const Clock::time_point now = Clock::now();
      if (stopping_) {
        if (!kill_sent_ && running_count() > 0 && now >= kill_deadline_) {
          kill_remaining("did not stop within " + seconds_text(options_.stop_timeout_s) + "; ");
        }
        continue;
      }
      for (Child& child : children_) {
        if (child.restart_at && now >= *child.restart_at) {
          child.restart_at.reset();
          if (!start(child)) break;
        }
      }
    }
    return result_;
  }

 private:
  void say(const std::string& text) const { emit(options_.own_prefix + text + "\n"); }

  void emit(const std::string& lines) const {
    if (lines.empty()) return;
    if (options_.output) {
      options_.output(lines);
    } else {
      write_all(STDOUT_FILENO, lines);
    }
  }

  int running_count() const {
    return static_cast<int>(std::count_if(children_.begin(), children_.end(),
                                          [](const Child& c) { return c.pid > 0; }));
  }

  /// Forks and execs `child`; on failure records kStartFailed and begins the stop.
  bool start(Child& child) {
    std::string error;
    if (!spawn(child, &error)) {
      result_.status = SupervisorResult::Status::kStartFailed;
      result_.message = "cannot start process '" + child.spec->name + "': " + error;
      say(result_.message);
      begin_stop();
      return false;
    }
    say("started process '" + child.spec->name + "' (pid " + std::to_string(child.pid) +
        (child.restarts > 0 ? ", restart " + std::to_string(child.restarts) : std::string()) + ")");
    return true;
  }

  bool spawn(Child& child, std::string* error) {
    const ChildSpec& spec = *child.spec;
    std::vector<std::string> args = spec.command;
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    const std::string executable = spec.executable.empty() ? spec.command[0] : spec.executable;

    int out_pipe[2] = {-1, -1};
    int err_pipe[2] = {-1, -1};
    int exec_pipe[2] = {-1, -1};
    auto close_all = [&] {
      for (int* fd :
           {&out_pipe[0], &out_pipe[1], &err_pipe[0], &err_pipe[1], &exec_pipe[0], &exec_pipe[1]}) {
        close_fd(*fd);
      }
    };
    if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0 ||
        pipe2(exec_pipe, O_CLOEXEC) != 0) {
      *error = std::string("pipe: ") + std::strerror(errno);
      close_all();
      return false;
    }
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
      *error = std::string("fork: ") + std::strerror(errno);
      close_all();
      return false;
    }
    if (pid == 0)
      exec_child(parent, executable.c_str(), argv.data(), out_pipe[1], err_pipe[1], exec_pipe[1]);
    setpgid(pid, pid);  // also done by the child; whichever runs first wins the race
    close_fd(out_pipe[1]);
    close_fd(err_pipe[1]);
    close_fd(exec_pipe[1]);
    // The exec pipe closes on a successful exec, or carries the child's errno.
    int exec_errno = 0;
    ssize_t n = 0;
    do {
      n = read(exec_pipe[0], &exec_errno, sizeof exec_errno);
    } while (n < 0 && errno == EINTR);
    close_fd(exec_pipe[0]);
    if (n > 0) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      *error = "cannot execute '" + executable + "': " + std::strerror(exec_errno);
      close_all();
      return false;
    }
    fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
    fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);
    child.pid = pid;
    child.pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
    child.out.fd = out_pipe[0];
    child.err.fd = err_pipe[0];
    child.started_at = Clock::now();
    child.sigkilled = false;
    return true;
  }

  /// Blocks until output, an exit, a stop request or the next deadline.
  void wait_for_events() {
    std::vector<pollfd> fds{{wake_fd_, POLLIN, 0}};
    std::vector<Stream*> streams;
    bool exits_need_polling = false;
    for (Child& child : children_) {  // streams first: fds[1 + i] is streams[i]
      for (Stream* stream : {&child.out, &child.err}) {
        if (stream->fd < 0) continue;
        fds.push_back({stream->fd, POLLIN, 0});
        streams.push_back(stream);
      }
    }
    for (const Child& child : children_) {  // then exits, handled by reap()
      if (child.pid > 0 && child.pidfd >= 0) fds.push_back({child.pidfd, POLLIN, 0});
      if (child.pid > 0 && child.pidfd < 0) exits_need_polling = true;
    }
    std::optional<Clock::time_point> deadline;
    auto consider = [&deadline](Clock::time_point t) {
      if (!deadline || t < *deadline) deadline = t;
    };
    if (stopping_ && !kill_sent_) consider(kill_deadline_);
    for (const Child& child : children_) {
      if (child.restart_at) consider(*child.restart_at);
    }
    if (exits_need_polling) consider(Clock::now() + kReapPollPeriod);
    int timeout_ms = -1;
    if (deadline) {
      const auto wait = std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now());
      timeout_ms = static_cast<int>(std::max<std::chrono::milliseconds::rep>(0, wait.count()));
    }
    if (poll(fds.data(), fds.size(), timeout_ms) <= 0) return;  // timeout or EINTR
    if (fds[0].revents != 0) {
      char drain[64];
      while (read(wake_fd_, drain, sizeof drain) > 0) {
      }
    }
    for (std::size_t i = 0; i < streams.size(); ++i) {
      if (fds[i + 1].revents != 0) read_stream(*streams[i], false);
    }
  }

  /// Reads what is available; at EOF or when `until_end`, flushes the partial line.
  void read_stream(Stream& stream, bool until_end) {
    if (buffer_.empty()) buffer_.resize(kReadChunkBytes);
    while (stream.fd >= 0) {
      const ssize_t n = read(stream.fd, buffer_.data(), buffer_.size());
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        emit(stream.prefixer.feed(buffer_.data(), static_cast<std::size_t>(n)));
        if (until_end) continue;
        return;  // one chunk per wake-up, so that no child starves the others
      }
      if (n == 0 || errno != EAGAIN || until_end) {
        // EOF, an error, or (at exit) nothing more now: a grandchild may keep the
        // pipe open, but what the child itself printed has all been read.
        emit(stream.prefixer.finish());
        close_fd(stream.fd);
      }
      return;
    }
  }

  void close_fds(Child& child) {
    close_fd(child.out.fd);
    close_fd(child.err.fd);
    close_fd(child.pidfd);
  }

  void reap() {
    for (Child& child : children_) {
      if (child.pid <= 0) continue;
      int status = 0;
      const pid_t result = waitpid(child.pid, &status, WNOHANG);
      // ECHILD: someone else reaped it (a waitpid(-1) elsewhere); it is gone all the same.
      const bool reaped_elsewhere = result < 0 && errno == ECHILD;
      if (result != child.pid && !reaped_elsewhere) continue;
      read_stream(child.out, true);
      read_stream(child.err, true);
      close_fds(child);
      const pid_t pid = child.pid;
      child.pid = -1;
      on_exit(child, pid, reaped_elsewhere ? std::nullopt : std::optional<int>(status));
    }
  }

  std::string exit_reason(std::optional<int> wait_status) const {
    if (!wait_status) return "exited (status unknown: it was reaped outside the supervisor)";
    const int status = *wait_status;
    std::string reason = describe_wait_status(status);
    if (WIFEXITED(status) && options_.describe_exit_status) {
      const std::string words = options_.describe_exit_status(WEXITSTATUS(status));
      if (!words.empty()) reason += " (" + words + ")";
    }
    return reason;
  }

  void on_exit(Child& child, pid_t pid, std::optional<int> status) {
    const std::string& name = child.spec->name;
    if (stopping_) {
      say("process '" + name + "' stopped: " + exit_reason(status));
      return;
    }
    std::string reason = exit_reason(status);
    if (status && WIFEXITED(*status) && options_.is_finish_status &&
        options_.is_finish_status(WEXITSTATUS(*status))) {
      on_finish(child, WEXITSTATUS(*status), reason);
      return;
    }
    if (status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0) {
      reason += " while it was expected to run";
    }
    const Clock::time_point now = Clock::now();
    const double uptime_s = std::chrono::duration<double>(now - child.started_at).count();
    if (uptime_s >= options_.backoff.reset_after_s) child.consecutive_failures = 0;
    if (options_.max_restarts && child.restarts >= *options_.max_restarts) {
      const int limit = *options_.max_restarts;
      result_.status = SupervisorResult::Status::kRestartLimit;
      result_.message = "process '" + name + "' " + reason + "; not restarting: " +
                        (limit == 0 ? std::string("restarts are disabled")
                                    : "it was already restarted " + std::to_string(child.restarts) +
                                          " times (the limit)");
      say(result_.message);
      begin_stop();
      return;
    }
    ++child.consecutive_failures;
    ++child.restarts;
    const double delay_s = backoff_delay_s(options_.backoff, child.consecutive_failures);
    say("process '" + name + "' " + reason + "; restarting in " + seconds_text(delay_s) +
        " (restart " + std::to_string(child.restarts) + ")");
    child.restart_at =
        now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s));
    if (options_.after_unexpected_exit) options_.after_unexpected_exit(name, pid);
  }

  void on_finish(Child& child, int exit_status, const std::string& reason) {
    child.finished = true;
    if (exit_status != 0 && result_.finish_status == 0) result_.finish_status = exit_status;
    std::vector<std::string> unfinished;
    for (const Child& other : children_) {
      if (!other.finished) unfinished.push_back(other.spec->name);
    }
    const std::string finished = "process '" + child.spec->name + "' finished: " + reason;
    if (!unfinished.empty() && !options_.stop_all_when_one_finishes && !child.spec->ends_run) {
      std::string names;
      for (const std::string& name : unfinished) names += (names.empty() ? "" : ", ") + name;
      say(finished + "; still supervising " + names);
      return;
    }
    result_.status = SupervisorResult::Status::kFinished;
    result_.message = unfinished.empty()
                          ? (children_.size() == 1 ? finished : "every process finished")
                          : finished + "; the others were stopped";
    say(unfinished.empty() ? finished : finished + "; stopping the others");
    begin_stop();
  }

  void begin_stop() {
    stopping_ = true;
    for (Child& child : children_) child.restart_at.reset();
    const int running = running_count();
    if (running == 0) return;
    say("stopping " + std::to_string(running) + " process" + (running == 1 ? "" : "es") +
        ": SIGTERM, then SIGKILL after " + seconds_text(options_.stop_timeout_s));
    for (const Child& child : children_) {
      if (child.pid > 0) signal_child(child.pid, SIGTERM);
    }
    kill_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(options_.stop_timeout_s));
  }

  void kill_remaining(const std::string& why) {
    kill_sent_ = true;
    for (Child& child : children_) {
      if (child.pid <= 0 || child.sigkilled) continue;
      say("process '" + child.spec->name + "' " + why + "sending SIGKILL");
      signal_child(child.pid, SIGKILL);
      child.sigkilled = true;
      result_.killed.push_back(child.spec->name);
    }
  }

  const SupervisorOptions& options_;
  const std::atomic<int>& stop_requests_;
  const int wake_fd_;
  std::vector<Child> children_;
  std::vector<char> buffer_;
  SupervisorResult result_;
  int handled_stop_requests_ = 0;
  bool stopping_ = false;
  bool kill_sent_ = false;
  Clock::time_point kill_deadline_;
};

}  // namespace

std::string BackoffPolicy::problem() const {
  if (!std::isfinite(initial_delay_s) || initial_delay_s <= 0.0) {
    return "backoff.initial_delay_s is " + std::to_string(initial_delay_s) +
           "; it must be a positive number of seconds";
  }
  if (!std::isfinite(max_delay_s) || max_delay_s < initial_delay_s) {
    return "backoff.max_delay_s is " + std::to_string(max_delay_s) +
           "; it must be at least initial_delay_s (" + std::to_string(initial_delay_s) + " s)";
  }
  if (!std::isfinite(reset_after_s) || reset_after_s < 0.0) {
    return "backoff.reset_after_s is " + std::to_string(reset_after_s) +
           "; it must be a non-negative number of seconds";
  }
  return "";
}

double backoff_delay_s(const BackoffPolicy& policy, int consecutive_failures) {
  double delay_s = policy.initial_delay_s;
  for (int i = 1; i < consecutive_failures && delay_s < policy.max_delay_s; ++i) delay_s *= 2.0;
  return std::min(delay_s, policy.max_delay_s);
}

LinePrefixer::LinePrefixer(std::string prefix, std::size_t max_line_bytes)
    : prefix_(std::move(prefix)), max_line_bytes_(std::max<std::size_t>(1, max_line_bytes)) {}

std::string LinePrefixer::feed(const char* data, std::size_t size) {
  std::string lines;
  const char* const end = data + size;
  while (data < end) {
    const void* found = std::memchr(data, '\n', static_cast<std::size_t>(end - data));
    if (found == nullptr) {
      partial_.append(data, end);
      while (partial_.size() >= max_line_bytes_) {  // never hold more than one long line
        lines += prefix_;
        lines.append(partial_, 0, max_line_bytes_);
        lines += '\n';
        partial_.erase(0, max_line_bytes_);
      }
      break;
    }
    const char* newline = static_cast<const char*>(found);
    lines += prefix_;
    lines += partial_;
    lines.append(data, newline + 1);
    partial_.clear();
    data = newline + 1;
  }
  return lines;
}

std::string LinePrefixer::finish() {
  if (partial_.empty()) return "";
  std::string line = prefix_ + partial_ + "\n";
  partial_.clear();
  return line;
}

std::string SupervisorOptions::problem() const {
  std::string backoff_problem = backoff.problem();
  if (!backoff_problem.empty()) return backoff_problem;
  if (max_restarts && *max_restarts < 0) {
    return "max_restarts is " + std::to_string(*max_restarts) +
           "; it must be >= 0 (0: never restart), or unset for no limit";
  }
  if (!std::isfinite(stop_timeout_s) || stop_timeout_s < 0.0) {
    return "stop_timeout_s is " + std::to_string(stop_timeout_s) +
           "; it must be a non-negative number of seconds";
  }
  return "";
}

std::string describe_wait_status(int wait_status) {
  if (WIFEXITED(wait_status)) {
    return "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  }
  if (WIFSIGNALED(wait_status)) {
    const int signal_number = WTERMSIG(wait_status);
    const char* name = signal_name(signal_number);
    return "was killed by signal " + std::to_string(signal_number) +
           (name != nullptr ? std::string(" (") + name + ")" : std::string()) +
           (WCOREDUMP(wait_status) ? " (core dumped)" : "");
  }
  return "changed state (wait status " + std::to_string(wait_status) + ")";
}

ProcessSupervisor::ProcessSupervisor(std::vector<ChildSpec> children, SupervisorOptions options)
    : specs_(std::move(children)), options_(std::move(options)) {
  if (specs_.empty()) throw std::invalid_argument("ProcessSupervisor: no processes to supervise");
  std::set<std::string> names;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const ChildSpec& spec = specs_[i];
    if (spec.name.empty()) {
      throw std::invalid_argument("ProcessSupervisor: process " + std::to_string(i) +
                                  " has an empty name");
    }
    if (!names.insert(spec.name).second) {
      throw std::invalid_argument("ProcessSupervisor: two processes are named '" + spec.name +
                                  "'; names must be unique");
    }
    if (spec.command.empty() || spec.command[0].empty()) {
      throw std::invalid_argument("ProcessSupervisor: process '" + spec.name +
                                  "' has an empty command");
    }
  }
  const std::string problem = options_.problem();
  if (!problem.empty()) throw std::invalid_argument("ProcessSupervisor: " + problem);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw std::runtime_error(std::string("ProcessSupervisor: pipe: ") + std::strerror(errno));
  }
  wake_read_fd_ = fds[0];
  wake_write_fd_ = fds[1];
}

ProcessSupervisor::~ProcessSupervisor() {
  close_fd(wake_read_fd_);
  close_fd(wake_write_fd_);
}

SupervisorResult ProcessSupervisor::run() {
  if (ran_) throw std::logic_error("ProcessSupervisor::run() called twice");
  ran_ = true;
  Supervision supervision(specs_, options_, stop_requests_, wake_read_fd_);
  return supervision.run();
}

void ProcessSupervisor::request_stop() {
  stop_requests_.fetch_add(1);
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = write(wake_write_fd_, &byte, 1);
}

}  // namespace flisp::core::supervisor

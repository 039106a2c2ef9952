// Test support: run a program as a child process, read what it prints, and
// wait on conditions with a deadline (tests never sleep for a fixed time).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <mutex>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace flisp::test {

class ChildProcess {
 public:
  /// Starts `argv[0]` with `argv`, stdout and stderr merged into one captured stream.
  /// `env` entries ("NAME=value") are added to the inherited environment.
  explicit ChildProcess(std::vector<std::string> argv, std::vector<std::string> env = {});
  /// Sends SIGKILL if still running, then reaps.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Everything printed so far.
  std::string output() const;
  /// Waits until the output matches `pattern`; false on timeout or exit.
  bool wait_for_output(const std::string& pattern, std::chrono::milliseconds timeout);
  /// Number of (non-overlapping) matches of `pattern` in the output so far.
  std::size_t count_matches(const std::string& pattern) const;
  void send_signal(int signal_number);
  /// Waits for exit; returns the exit status, 128+signal if killed, or -1 on timeout.
  /// After an exit, output() holds everything the child printed (up to 5 s more
  /// for the end of its output, which a grandchild may still hold open).
  int wait_exit(std::chrono::milliseconds timeout);
  bool running();

 private:
  void read_loop(int fd);
  pid_t pid_ = -1;
  int exit_status_ = -1;
  bool exited_ = false;
  bool output_closed_ = false;  // the reader saw end of file (guarded by mutex_)
  mutable std::mutex mutex_;
  std::string output_;
  std::thread reader_;
};

/// Polls `condition` every 10 ms until true or `timeout`; returns its last value.
bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout);

/// Path of the built `flisp` program (from FLISP_BUILD_DIR).
std::string flisp_program();
/// Path inside the source tree (from FLISP_SOURCE_DIR).
std::string source_path(const std::string& relative);
/// A fresh temporary directory for one test.
std::string make_temp_dir(const std::string& prefix);
/// Writes `text` to `path`.
void write_file(const std::string& path, const std::string& text);

/// Removes Fast DDS shared-memory files that no live process uses.
void clean_dds_shared_memory();

}  // namespace flisp::test

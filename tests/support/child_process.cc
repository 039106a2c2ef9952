#include "tests/support/child_process.h"

#include "core/supervisor/shm_leftovers.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace flisp::test {

ChildProcess::ChildProcess(std::vector<std::string> argv, std::vector<std::string> env) {
  // Close-on-exec: a child that another thread forks at the same time must not
  // inherit our write end (our reader would not see end of file until it exits);
  // dup2 below clears the flag on the child's stdout and stderr.
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    for (const std::string& entry : env) putenv(const_cast<char*>(entry.c_str()));
    std::vector<char*> c_argv;
    for (auto& arg : argv) c_argv.push_back(arg.data());
    c_argv.push_back(nullptr);
    execv(c_argv[0], c_argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  reader_ = std::thread([this, fd = pipe_fds[0]] { read_loop(fd); });
}

ChildProcess::~ChildProcess() {
  if (running()) {
    kill(pid_, SIGKILL);
    wait_exit(std::chrono::seconds(10));
  }
  if (reader_.joinable()) reader_.join();
}

void ChildProcess::read_loop(int fd) {
  char buffer[4096];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    std::lock_guard<std::mutex> lock(mutex_);
    output_.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  std::lock_guard<std::mutex> lock(mutex_);
  output_closed_ = true;
}

std::string ChildProcess::output() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return output_;
}

bool ChildProcess::wait_for_output(const std::string& pattern, std::chrono::milliseconds timeout) {
  const std::regex re(pattern);
  return wait_until([&] { return std::regex_search(output(), re); }, timeout);
}

std::size_t ChildProcess::count_matches(const std::string& pattern) const {
  const std::regex re(pattern);
  const std::string text = output();
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

void ChildProcess::send_signal(int signal_number) {
  if (!exited_) kill(pid_, signal_number);
}

bool ChildProcess::running() {
  if (exited_) return false;
  int status = 0;
  const pid_t result = waitpid(pid_, &status, WNOHANG);
  if (result == pid_) {
    exited_ = true;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  return true;
}

int ChildProcess::wait_exit(std::chrono::milliseconds timeout) {
  if (!wait_until([this] { return !running(); }, timeout)) return -1;
  // The reader thread may not have read the last lines yet: a test checking the
  // output right after the exit would miss them.
  wait_until(
      [this] {
        std::lock_guard<std::mutex> lock(mutex_);
        return output_closed_;
      },
      std::chrono::seconds(5));
  return exit_status_;
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (condition()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

namespace {
std::string env_or_throw(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) throw std::runtime_error(std::string(name) + " is not set; run via ctest");
  return value;
}
}  // namespace

std::string flisp_program() { return env_or_throw("FLISP_BUILD_DIR") + "/apps/flisp"; }

std::string source_path(const std::string& relative) {
  return env_or_throw("FLISP_SOURCE_DIR") + "/" + relative;
}

std::string make_temp_dir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

void clean_dds_shared_memory() { core::supervisor::remove_unused_dds_shm_files(); }

}  // namespace flisp::test

// The supervisor behind `flisp launch`, with /bin/sh children (no DDS).
#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/supervisor/process_supervisor.h"
#include "core/supervisor/shm_leftovers.h"
#include "tests/support/child_process.h"

namespace flisp::core::supervisor {
namespace {

using namespace std::chrono_literals;
using Status = SupervisorResult::Status;

constexpr auto kPatience = 10s;  // upper bound for every wait; none is a fixed sleep

/// Collects what the supervisor prints, for any thread to read.
class Output {
 public:
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& lines) {
      std::lock_guard<std::mutex> lock(mutex_);
      text_ += lines;
    };
  }
  std::string text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }
  std::size_t count(const std::string& needle) const {
    const std::string all = text();
    std::size_t n = 0;
    for (std::size_t at = all.find(needle); at != std::string::npos;
         at = all.find(needle, at + needle.size())) {
      ++n;
    }
    return n;
  }
  bool contains(const std::string& needle) const { return count(needle) > 0; }
  bool wait_for(const std::string& needle, std::size_t times = 1) const {
    return test::wait_until([&] { return count(needle) >= times; }, kPatience);
  }

 private:
  mutable std::mutex mutex_;
  std::string text_;
};

ChildSpec shell(const std::string& name, const std::string& script) {
  return {name, {"/bin/sh", "-c", script}, ""};
}

/// Fast restarts so that the tests take milliseconds, not seconds.
SupervisorOptions fast_options(Output& output) {
  SupervisorOptions options;
  options.backoff.initial_delay_s = 0.05;
  options.backoff.max_delay_s = 0.2;
  options.stop_timeout_s = 5.0;
  options.output = output.sink();
  return options;
}

/// Runs the supervisor on its own thread (as `flisp launch` runs it on main, with
/// SIGINT/SIGTERM blocked as StopSignals leaves them).
class Running {
 public:
  explicit Running(ProcessSupervisor& supervisor)
      : supervisor_(supervisor), thread_([this] {
          sigset_t blocked;
          sigemptyset(&blocked);
          sigaddset(&blocked, SIGINT);
          sigaddset(&blocked, SIGTERM);
          pthread_sigmask(SIG_BLOCK, &blocked, nullptr);
          result_ = supervisor_.run();
          std::lock_guard<std::mutex> lock(mutex_);
          done_ = true;
        }) {}
  ~Running() {
    if (thread_.joinable()) {
      supervisor_.request_stop();
      supervisor_.request_stop();
      thread_.join();
    }
  }
  bool wait_done(std::chrono::milliseconds timeout) {
    return test::wait_until(
        [this] {
          std::lock_guard<std::mutex> lock(mutex_);
          return done_;
        },
        timeout);
  }
  SupervisorResult join() {
    thread_.join();
    return result_;
  }

 private:
  ProcessSupervisor& supervisor_;
  std::mutex mutex_;
  bool done_ = false;
  SupervisorResult result_;
  std::thread thread_;
};

bool process_gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  return close == std::string::npos || line.substr(close + 2, 1) == "Z";  // dead, not reaped
}

TEST_CASE("backoff doubles from the initial delay up to the maximum") {
  const BackoffPolicy policy;  // 0.5 s, capped at 10 s
  CHECK(backoff_delay_s(policy, 1) == Approx(0.5));
  CHECK(backoff_delay_s(policy, 2) == Approx(1.0));
  CHECK(backoff_delay_s(policy, 3) == Approx(2.0));
  CHECK(backoff_delay_s(policy, 4) == Approx(4.0));
  CHECK(backoff_delay_s(policy, 5) == Approx(8.0));
  CHECK(backoff_delay_s(policy, 6) == Approx(10.0));
  CHECK(backoff_delay_s(policy, 7) == Approx(10.0));
  CHECK(backoff_delay_s(policy, 1000) == Approx(10.0));

  BackoffPolicy custom;
  custom.initial_delay_s = 0.1;
  custom.max_delay_s = 0.3;
  CHECK(backoff_delay_s(custom, 2) == Approx(0.2));
  CHECK(backoff_delay_s(custom, 3) == Approx(0.3));
}

TEST_CASE("bad supervisor options are rejected with the field and value") {
  SupervisorOptions options;
  CHECK(options.problem().empty());
  options.backoff.initial_delay_s = 0.0;
  CHECK_THAT(options.problem(), Catch::Contains("backoff.initial_delay_s"));
  options = SupervisorOptions{};
  options.backoff.max_delay_s = 0.1;
  CHECK_THAT(options.problem(), Catch::Contains("backoff.max_delay_s"));
  options = SupervisorOptions{};
  options.max_restarts = -1;
  CHECK_THAT(options.problem(), Catch::Contains("max_restarts is -1"));
  options = SupervisorOptions{};
  options.stop_timeout_s = -2.0;
  CHECK_THAT(options.problem(), Catch::Contains("stop_timeout_s"));
  CHECK_THROWS_WITH(ProcessSupervisor({shell("a", "true")}, options),
                    Catch::Contains("stop_timeout_s"));
  CHECK_THROWS_WITH(ProcessSupervisor({}, SupervisorOptions{}), Catch::Contains("no processes"));
  CHECK_THROWS_WITH(ProcessSupervisor({shell("a", "true"), shell("a", "true")}, {}),
                    Catch::Contains("two processes are named 'a'"));
  CHECK_THROWS_WITH(ProcessSupervisor({{"a", {}, ""}}, {}), Catch::Contains("empty command"));
}

TEST_CASE("lines are prefixed; partial lines wait for their newline") {
  LinePrefixer prefixer("[p] ");
  CHECK(prefixer.feed("hel") == "");
  CHECK(prefixer.feed("lo\nwor") == "[p] hello\n");
  CHECK(prefixer.feed("ld\n\nlast") == "[p] world\n[p] \n");
  CHECK(prefixer.finish() == "[p] last\n");
  CHECK(prefixer.finish() == "");
  CHECK(prefixer.feed("a\nb\n") == "[p] a\n[p] b\n");
  CHECK(prefixer.finish() == "");
}

TEST_CASE("a partial line longer than the limit is emitted in pieces") {
  LinePrefixer prefixer("> ", 4);
  CHECK(prefixer.feed("abcdefghij") == "> abcd\n> efgh\n");
  CHECK(prefixer.feed("k\n") == "> ijk\n");
}

TEST_CASE("wait statuses are described") {
  int status = 0;
  const pid_t exiting = fork();
  if (exiting == 0) _exit(70);
  waitpid(exiting, &status, 0);
  CHECK(describe_wait_status(status) == "exited with status 70");
  const pid_t killed = fork();
  if (killed == 0) {
    pause();
    _exit(0);
  }
  kill(killed, SIGKILL);
  waitpid(killed, &status, 0);
  CHECK(describe_wait_status(status) == "was killed by signal 9 (SIGKILL)");
}

TEST_CASE("children's stdout and stderr are prefixed with their name, partial lines included") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.max_restarts = 0;
  ProcessSupervisor supervisor(
      {shell("talker", "echo out; echo err >&2; printf 'no newline'; exit 4")}, options);
  const SupervisorResult result = supervisor.run();
  CHECK(result.status == Status::kRestartLimit);
  const std::string text = output.text();
  CHECK_THAT(text, Catch::Contains("[launch] started process 'talker' (pid "));
  CHECK_THAT(text, Catch::Contains("[talker] out\n"));
  CHECK_THAT(text, Catch::Contains("[talker] err\n"));
  CHECK_THAT(text, Catch::Contains("[talker] no newline\n"));
  CHECK_THAT(text, Catch::Contains("[launch] process 'talker' exited with status 4; not "
                                   "restarting: restarts are disabled\n"));
}

TEST_CASE("a child that exits is restarted with backoff until max_restarts") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.max_restarts = 3;
  options.describe_exit_status = [](int status) {
    return status == 70 ? std::string("component failed") : std::string();
  };
  ProcessSupervisor supervisor({shell("producer", "echo up; exit 70")}, options);
  const auto started = std::chrono::steady_clock::now();
  const SupervisorResult result = supervisor.run();
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  CHECK(result.status == Status::kRestartLimit);
  CHECK_THAT(result.message, Catch::Contains("process 'producer' exited with status 70 "
                                             "(component failed); not restarting: it was "
                                             "already restarted 3 times"));
  CHECK(output.count("[producer] up\n") == 4);  // the first run and 3 restarts
  const std::string text = output.text();
  CHECK_THAT(text, Catch::Contains("[launch] process 'producer' exited with status 70 (component "
                                   "failed); restarting in 0.05 s (restart 1)\n"));
  CHECK_THAT(text, Catch::Contains("restarting in 0.1 s (restart 2)\n"));
  CHECK_THAT(text, Catch::Contains("restarting in 0.2 s (restart 3)\n"));
  CHECK_THAT(text, Catch::Contains("(pid "));
  CHECK_THAT(text, Catch::Contains(", restart 3)\n"));
  CHECK(elapsed_s >= 0.05 + 0.1 + 0.2);
}

TEST_CASE("the backoff starts again after a child stayed up long enough") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.backoff.reset_after_s = 0.1;
  options.max_restarts = 3;
  ProcessSupervisor supervisor({shell("slow", "sleep 0.2; exit 1")}, options);
  CHECK(supervisor.run().status == Status::kRestartLimit);
  CHECK(output.count("restarting in 0.05 s") == 3);
  CHECK_FALSE(output.contains("restarting in 0.1 s"));
}

TEST_CASE("exit status 0 while running counts as an unexpected exit") {
  Output output;
  ProcessSupervisor supervisor({shell("quitter", "echo bye")}, fast_options(output));
  Running running(supervisor);
  REQUIRE(output.wait_for("(restart 3)"));
  CHECK(
      output.contains("[launch] process 'quitter' exited with status 0 while it was expected "
                      "to run; restarting in 0.05 s (restart 1)"));
  supervisor.request_stop();
  const SupervisorResult result = running.join();
  CHECK(result.ok());
  CHECK(result.killed.empty());
}

TEST_CASE("one failing child does not disturb another until the limit stops both") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.max_restarts = 1;
  ProcessSupervisor supervisor(
      {shell("steady", "echo steady up; exec sleep 30"), shell("flaky", "sleep 0.1; exit 5")},
      options);
  const SupervisorResult result = supervisor.run();
  CHECK(result.status == Status::kRestartLimit);
  CHECK(output.count("[steady] steady up") == 1);
  CHECK(output.count("[launch] started process 'flaky'") == 2);
  CHECK(output.contains("[launch] process 'steady' stopped: was killed by signal 15 (SIGTERM)"));
  CHECK(result.killed.empty());
}

TEST_CASE("stop forwards SIGTERM to every child, even when the caller blocks SIGTERM") {
  Output output;
  const std::string script =
      "trap 'echo got TERM; exit 0' TERM; echo ready; while :; do sleep 0.05; done";
  ProcessSupervisor supervisor({shell("a", script), shell("b", script)}, fast_options(output));
  Running running(supervisor);
  REQUIRE(output.wait_for("[a] ready"));
  REQUIRE(output.wait_for("[b] ready"));
  supervisor.request_stop();
  REQUIRE(running.wait_done(kPatience));
  const SupervisorResult result = running.join();
  CHECK(result.ok());
  CHECK(result.killed.empty());
  CHECK(output.contains("[launch] stopping 2 processes: SIGTERM, then SIGKILL after 5 s"));
  CHECK(output.contains("[a] got TERM"));
  CHECK(output.contains("[b] got TERM"));
  CHECK(output.contains("[launch] process 'a' stopped: exited with status 0"));
  CHECK(output.contains("[launch] process 'b' stopped: exited with status 0"));
  CHECK_FALSE(output.contains("restarting"));
}

TEST_CASE("a child that ignores SIGTERM is killed after the stop timeout") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.stop_timeout_s = 0.3;
  ProcessSupervisor supervisor(
      {shell("stubborn", "trap '' TERM; echo ready; while :; do sleep 0.05; done"),
       shell("polite", "echo ready; exec sleep 30")},
      options);
  Running running(supervisor);
  REQUIRE(output.wait_for("[stubborn] ready"));
  REQUIRE(output.wait_for("[polite] ready"));
  const auto stop_requested = std::chrono::steady_clock::now();
  supervisor.request_stop();
  REQUIRE(running.wait_done(kPatience));
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stop_requested).count();
  const SupervisorResult result = running.join();
  CHECK(result.ok());
  CHECK(result.killed == std::vector<std::string>{"stubborn"});
  CHECK(stop_s >= 0.3);
  CHECK(stop_s < 5.0);
  CHECK(output.contains("[launch] process 'polite' stopped: was killed by signal 15 (SIGTERM)"));
  CHECK(output.contains("[launch] process 'stubborn' did not stop within 0.3 s; sending SIGKILL"));
  CHECK(output.contains("[launch] process 'stubborn' stopped: was killed by signal 9 (SIGKILL)"));
}

TEST_CASE("a second stop request kills at once") {
  Output output;
  SupervisorOptions options = fast_options(output);
  options.stop_timeout_s = 60.0;
  ProcessSupervisor supervisor(
      {shell("stubborn", "trap '' TERM; echo ready; while :; do sleep 0.05; done")}, options);
  Running running(supervisor);
  REQUIRE(output.wait_for("[stubborn] ready"));
  supervisor.request_stop();
  REQUIRE(output.wait_for("[launch] stopping 1 process:"));
  supervisor.request_stop();
  REQUIRE(running.wait_done(kPatience));
  const SupervisorResult result = running.join();
  CHECK(result.killed == std::vector<std::string>{"stubborn"});
  CHECK(output.contains("second stop request"));
}

TEST_CASE("a stop requested before run() starts nothing") {
  Output output;
  ProcessSupervisor supervisor({shell("never", "echo started")}, fast_options(output));
  supervisor.request_stop();
  const SupervisorResult result = supervisor.run();
  CHECK(result.ok());
  CHECK_FALSE(output.contains("started"));
}

TEST_CASE("a command that cannot be executed fails the run with the reason") {
  Output output;
  ProcessSupervisor supervisor(
      {shell("fine", "echo fine; exec sleep 30"), {"missing", {"/nonexistent/program"}, ""}},
      fast_options(output));
  const SupervisorResult result = supervisor.run();
  CHECK(result.status == Status::kStartFailed);
  CHECK_THAT(result.message, Catch::Contains("cannot start process 'missing': cannot execute "
                                             "'/nonexistent/program': No such file"));
  CHECK(output.contains("[launch] process 'fine' stopped"));
}

TEST_CASE("children die when the supervising process is SIGKILLed") {
  const std::string dir = test::make_temp_dir("flisp-supervisor");
  const std::string pid_file = dir + "/child.pid";
  const pid_t supervisor_process = fork();
  REQUIRE(supervisor_process >= 0);
  if (supervisor_process == 0) {
    SupervisorOptions options;
    options.output = [](const std::string&) {};
    ProcessSupervisor supervisor({shell("orphan", "echo $$ > " + pid_file + ".tmp; mv " + pid_file +
                                                      ".tmp " + pid_file + "; exec sleep 30")},
                                 options);
    supervisor.run();
    _exit(0);
  }
  pid_t child = -1;
  REQUIRE(test::wait_until(
      [&] {
        std::ifstream in(pid_file);
        return static_cast<bool>(in >> child);
      },
      kPatience));
  CHECK_FALSE(process_gone(child));
  kill(supervisor_process, SIGKILL);
  waitpid(supervisor_process, nullptr, 0);
  CHECK(test::wait_until([&] { return process_gone(child); }, kPatience));
  std::filesystem::remove_all(dir);
}

TEST_CASE("shared-memory files are grouped with their lock and mutex files") {
  CHECK(is_dds_shm_file("fastrtps_0123456789abcdef"));
  CHECK(is_dds_shm_file("sem.fastrtps_port7411_mutex"));
  CHECK(is_dds_shm_file("fast_datasharing_01.0f.78.fd.89.5e.46.13.00.00.00.00_0.0.1.4"));
  CHECK_FALSE(is_dds_shm_file("sem.other"));
  CHECK_FALSE(is_dds_shm_file("fastrtps"));
  CHECK(dds_shm_group("sem.fastrtps_port7411_mutex") == "fastrtps_port7411");
  CHECK(dds_shm_group("fastrtps_port7411_el") == "fastrtps_port7411");
  CHECK(dds_shm_group("fastrtps_port7411") == "fastrtps_port7411");
  CHECK(dds_shm_group("fastrtps_0123456789abcdef_el") == "fastrtps_0123456789abcdef");
}

TEST_CASE("only shared-memory files that no live process uses are removed") {
  const std::string dir = test::make_temp_dir("flisp-shm");
  for (const char* name :
       {"fastrtps_aaaaaaaaaaaaaaaa", "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_port7411",
        "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex", "fast_datasharing_open_0.0.1.3",
        "fast_datasharing_mapped_0.0.1.4", "fast_datasharing_dead_0.0.1.4", "unrelated"}) {
    test::write_file(dir + "/" + name, "0123456789");
  }
  // A live port: its lock file open. A data-sharing pool open, another only mapped.
  const int lock_fd = open((dir + "/fastrtps_port7411_el").c_str(), O_RDONLY);
  const int open_fd = open((dir + "/fast_datasharing_open_0.0.1.3").c_str(), O_RDONLY);
  const int map_fd = open((dir + "/fast_datasharing_mapped_0.0.1.4").c_str(), O_RDONLY);
  REQUIRE(lock_fd >= 0);
  REQUIRE(open_fd >= 0);
  REQUIRE(map_fd >= 0);
  void* mapped = mmap(nullptr, 10, PROT_READ, MAP_SHARED, map_fd, 0);
  REQUIRE(mapped != MAP_FAILED);
  close(map_fd);

  const std::vector<std::string> used = dds_shm_files_used_by(getpid(), dir);
  CHECK(used == std::vector<std::string>{"fast_datasharing_mapped_0.0.1.4",
                                         "fast_datasharing_open_0.0.1.3", "fastrtps_port7411_el"});

  ShmCleanupOptions options;
  options.directory = dir;
  options.use_fastdds_tool = false;
  ShmCleanupReport report = remove_unused_dds_shm_files(options);
  std::sort(report.removed.begin(), report.removed.end());
  CHECK(report.removed == std::vector<std::string>{"fast_datasharing_dead_0.0.1.4",
                                                   "fastrtps_aaaaaaaaaaaaaaaa",
                                                   "fastrtps_aaaaaaaaaaaaaaaa_el"});
  CHECK(report.in_use.size() == 5);
  CHECK(report.errors.empty());
  CHECK(std::filesystem::exists(dir + "/sem.fastrtps_port7411_mutex"));
  CHECK(std::filesystem::exists(dir + "/unrelated"));

  munmap(mapped, 10);
  close(open_fd);
  close(lock_fd);
  report = remove_unused_dds_shm_files(options);
  CHECK(report.removed.size() == 5);
  CHECK(std::filesystem::exists(dir + "/unrelated"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flisp::core::supervisor

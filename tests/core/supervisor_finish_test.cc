// The supervisor's finish rule (flisp launch): a child that exits with a finish
// status is done and never restarted; run() ends when every child finished, or
// at the first finish with stop_all_when_one_finishes. /bin/sh children, no DDS.
#include <catch2/catch.hpp>

#include <chrono>
#include <future>
#include <mutex>
#include <string>

#include "core/component.h"
#include "core/supervisor/process_supervisor.h"
#include "tests/support/child_process.h"

namespace flisp::core::supervisor {
namespace {

using namespace std::chrono_literals;
using Status = SupervisorResult::Status;

/// Everything the supervisor printed.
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

 private:
  mutable std::mutex mutex_;
  std::string text_;
};

ChildSpec shell(const std::string& name, const std::string& script) {
  return {name, {"/bin/sh", "-c", script}, ""};
}

SupervisorOptions finishing_options(Output& output) {
  SupervisorOptions options;
  options.backoff.initial_delay_s = 0.05;
  options.backoff.max_delay_s = 0.2;
  options.stop_timeout_s = 5.0;
  options.output = output.sink();
  options.is_finish_status = core::is_finish_status;
  return options;
}

/// run() with a deadline: a supervisor that does not end fails the test instead of hanging it.
SupervisorResult run_to_end(ProcessSupervisor& supervisor) {
  auto running = std::async(std::launch::async, [&supervisor] { return supervisor.run(); });
  if (running.wait_for(30s) != std::future_status::ready) {
    supervisor.request_stop();
    supervisor.request_stop();
    running.wait();
    FAIL("the supervisor did not end within 30 s");
  }
  return running.get();
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("children that finish are not restarted; run() ends when all have finished") {
  Output output;
  ProcessSupervisor supervisor({shell("done", "exit 0"), shell("failed", "exit 83")},
                               finishing_options(output));
  const SupervisorResult result = run_to_end(supervisor);
  const std::string text = output.text();
  INFO(text);
  CHECK(result.status == Status::kFinished);
  CHECK(result.ok());
  CHECK(result.finish_status == 83);
  CHECK(result.message == "every process finished");
  CHECK(text.find("restarting") == std::string::npos);
  CHECK(count(text, "[launch] started process") == 2);
  CHECK(text.find("[launch] process 'done' finished: exited with status 0") != std::string::npos);
  CHECK(text.find("[launch] process 'failed' finished: exited with status 83") !=
        std::string::npos);
}

TEST_CASE("a crashed child is restarted until it finishes") {
  // Run 1 is killed by a signal, run 2 exits 3 (an error), run 3 finishes with 0.
  const std::string dir = test::make_temp_dir("supervisor_finish");
  const std::string counter = dir + "/runs";
  const std::string script = "echo x >> " + counter + "; n=$(wc -l < " + counter +
                             "); if [ $n -eq 1 ]; then kill -KILL $$; fi; "
                             "if [ $n -eq 2 ]; then exit 3; fi; exit 0";
  Output output;
  ProcessSupervisor supervisor({shell("flaky", script)}, finishing_options(output));
  const SupervisorResult result = run_to_end(supervisor);
  const std::string text = output.text();
  INFO(text);
  CHECK(result.status == Status::kFinished);
  CHECK(result.finish_status == 0);
  CHECK(count(text, "restarting in") == 2);
  CHECK(text.find("was killed by signal 9 (SIGKILL); restarting") != std::string::npos);
  CHECK(text.find("exited with status 3; restarting") != std::string::npos);
  CHECK(text.find("[launch] process 'flaky' finished: exited with status 0") != std::string::npos);
}

TEST_CASE("an unfinished child keeps run() going after another finished") {
  // 'waiter' exits (finishes) once 'early' has finished and left its mark.
  const std::string mark = test::make_temp_dir("supervisor_finish") + "/early_done";
  Output output;
  ProcessSupervisor supervisor(
      {shell("early", "touch " + mark + "; exit 0"),
       shell("waiter", "while [ ! -e " + mark + " ]; do sleep 0.01; done; exit 81")},
      finishing_options(output));
  const SupervisorResult result = run_to_end(supervisor);
  const std::string text = output.text();
  INFO(text);
  CHECK(result.status == Status::kFinished);
  CHECK(result.finish_status == 81);
  CHECK(text.find("restarting") == std::string::npos);
  // Whichever was reaped first left the supervisor waiting for the other.
  CHECK(count(text, "; still supervising ") == 1);
}

TEST_CASE("with stop_all_when_one_finishes the first finish stops the others") {
  Output output;
  SupervisorOptions options = finishing_options(output);
  options.stop_all_when_one_finishes = true;
  ProcessSupervisor supervisor({shell("sleeper", "exec sleep 1000"), shell("mission", "exit 82")},
                               options);
  const SupervisorResult result = run_to_end(supervisor);
  const std::string text = output.text();
  INFO(text);
  CHECK(result.status == Status::kFinished);
  CHECK(result.finish_status == 82);
  CHECK(result.killed.empty());
  CHECK(result.message ==
        "process 'mission' finished: exited with status 82; the others were stopped");
  CHECK(text.find("[launch] process 'mission' finished: exited with status 82; stopping the "
                  "others") != std::string::npos);
  CHECK(text.find("[launch] process 'sleeper' stopped: was killed by signal 15 (SIGTERM)") !=
        std::string::npos);
}

TEST_CASE("a child marked ends_run stops the others when it finishes; others do not") {
  Output output;
  ChildSpec monitor = shell("monitor", "sleep 0.3; exit 0");
  monitor.ends_run = true;
  const std::string mark = test::make_temp_dir("supervisor_ends_run") + "/helper_done";
  ProcessSupervisor supervisor({shell("helper", "touch " + mark + "; exit 0"),
                                shell("sleeper", "exec sleep 1000"), monitor},
                               finishing_options(output));
  const SupervisorResult result = run_to_end(supervisor);
  const std::string text = output.text();
  INFO(text);
  CHECK(result.status == Status::kFinished);
  CHECK(result.finish_status == 0);
  CHECK(text.find("[launch] process 'helper' finished: exited with status 0; still supervising") !=
        std::string::npos);
  CHECK(text.find("[launch] process 'monitor' finished: exited with status 0; stopping the "
                  "others") != std::string::npos);
  CHECK(text.find("[launch] process 'sleeper' stopped: was killed by signal 15 (SIGTERM)") !=
        std::string::npos);
}

}  // namespace flisp::core::supervisor

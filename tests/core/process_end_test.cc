// A component ends its process (Component::request_shutdown): Process::wait()
// returns the status it gave, every component is stopped once in declaration
// order, the first request wins, a status launch would take for a crash is
// refused, and a context that runs no process says so. DDS domains 162-164.
#include <catch2/catch.hpp>

#include <chrono>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/recording_context.h"
#include "core/runtime/process.h"

namespace {

using namespace std::chrono_literals;

// Which components were stopped, in order (all tests run one process at a time).
std::mutex stops_mutex;
std::vector<std::string> stops;

void record_stop(const std::string& name) {
  std::lock_guard<std::mutex> lock(stops_mutex);
  stops.push_back(name);
}

std::vector<std::string> take_stops() {
  std::lock_guard<std::mutex> lock(stops_mutex);
  return std::move(stops);
}

struct EnderParams {
  uint32_t after_ticks = 3;
  int32_t exit_status = 0;
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("after_ticks", after_ticks, "timer ticks before it ends the process").range(1, 1000);
    d.field("exit_status", exit_status, "status it asks for").range(-1000, 1000);
  }
};

// Ends the process from its timer after `after_ticks` ticks.
class Ender : public flisp::core::Component {
 public:
  explicit Ender(flisp::core::ComponentContext& context)
      : Component(context), params_(declare_parameters<EnderParams>()) {
    declare_timer("tick", 0.005, [this] {
      if (++ticks_ == params_.after_ticks) request_shutdown("work done", params_.exit_status);
    });
  }
  void stop() override { record_stop(name()); }

 private:
  EnderParams params_;
  uint32_t ticks_ = 0;
};

// Asks from a thread of its own, twice: first 82, then 0.
class ThreadEnder : public flisp::core::Component {
 public:
  explicit ThreadEnder(flisp::core::ComponentContext& context) : Component(context) {}
  void start() override {
    thread_ = std::thread([this] {
      request_shutdown("gave up", 82);
      request_shutdown("changed its mind", 0);
    });
  }
  void stop() override {
    thread_.join();
    record_stop(name());
  }

 private:
  std::thread thread_;
};

// Does nothing but note its stop().
class Bystander : public flisp::core::Component {
 public:
  explicit Bystander(flisp::core::ComponentContext& context) : Component(context) {}
  void stop() override { record_stop(name()); }
};

// wait() with a deadline, so that a broken request fails the test instead of hanging it.
int wait_for_end(flisp::core::runtime::Process& process) {
  auto waiting = std::async(std::launch::async, [&process] { return process.wait(); });
  if (waiting.wait_for(30s) != std::future_status::ready) {
    process.request_stop();
    waiting.wait();
    FAIL("the process did not end within 30 s");
  }
  return waiting.get();
}

flisp::core::Deployment deployment(int domain, const std::string& components) {
  return flisp::core::parse_deployment("name: process_end\ndomain_id: " + std::to_string(domain) +
                                           "\ntransport: {interfaces: [127.0.0.1]}\n"
                                           "processes:\n  - name: p\n    components:\n" +
                                           components,
                                       "process_end.yaml");
}

}  // namespace

FLISP_REGISTER_COMPONENT("test/ender", Ender, "ends its process after a few timer ticks")
FLISP_REGISTER_COMPONENT("test/thread_ender", ThreadEnder, "ends its process from a thread")
FLISP_REGISTER_COMPONENT("test/bystander", Bystander, "notes its stop()")

TEST_CASE("a component ends its process: wait() returns its status, all stop in order") {
  const auto d = deployment(162,
                            "      - {name: first, type: test/bystander}\n"
                            "      - {name: ender, type: test/ender, params: {exit_status: 81}}\n"
                            "      - {name: last, type: test/bystander}\n");
  take_stops();
  flisp::core::runtime::Process process(d, "p");
  process.start();
  CHECK(wait_for_end(process) == 81);
  process.stop();
  CHECK(take_stops() == std::vector<std::string>{"first", "ender", "last"});
}

TEST_CASE("the first request decides the status; one from another thread counts") {
  const auto d = deployment(163, "      - {name: ender, type: test/thread_ender}\n");
  take_stops();
  flisp::core::runtime::Process process(d, "p");
  process.start();
  CHECK(wait_for_end(process) == 82);
  process.stop();
  CHECK(take_stops() == std::vector<std::string>{"ender"});
}

TEST_CASE("a status that is not a finish status fails the component (exit 70)") {
  // 1 would read as an error exit to flisp launch, which restarts such processes.
  const auto d = deployment(164,
                            "      - {name: ender, type: test/ender, params: {exit_status: 1}}\n"
                            "      - {name: last, type: test/bystander}\n");
  take_stops();
  flisp::core::runtime::Process process(d, "p");
  process.start();
  CHECK(wait_for_end(process) == flisp::core::runtime::kExitComponentFailed);
  process.stop();
  // The failed component gets no stop(); the others still do.
  CHECK(take_stops() == std::vector<std::string>{"last"});
}

TEST_CASE("finish statuses are 0 and 80..99") {
  CHECK(flisp::core::is_finish_status(0));
  CHECK(flisp::core::is_finish_status(80));
  CHECK(flisp::core::is_finish_status(99));
  CHECK_FALSE(flisp::core::is_finish_status(1));
  CHECK_FALSE(flisp::core::is_finish_status(70));
  CHECK_FALSE(flisp::core::is_finish_status(79));
  CHECK_FALSE(flisp::core::is_finish_status(100));
  CHECK_FALSE(flisp::core::is_finish_status(-1));
}

TEST_CASE("a context that runs no process refuses the request, naming the component") {
  const auto d = deployment(0, "      - {name: ender, type: test/ender, params: {after_ticks: 1}}\n");
  flisp::core::RecordingContext context(d.processes[0].components[0],
                                        flisp::core::ClockMode::kReal);
  auto component = flisp::core::ComponentRegistry::find("test/ender")->factory(context);
  REQUIRE(context.timers().size() == 1);
  try {
    context.timers()[0].handler();
    FAIL("no error");
  } catch (const std::logic_error& error) {
    CHECK_THAT(error.what(), Catch::Contains("component 'ender' asked to end its process (work "
                                             "done, exit status 0) in a context that runs no "
                                             "process"));
  }
}

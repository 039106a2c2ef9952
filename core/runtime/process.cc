#include "core/runtime/process.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/runtime/clock_skew.h"
#include "core/runtime/component_host.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/process_clock.h"
#include "core/runtime/process_logger.h"
#include "core/runtime/timer_scheduler.h"
#include "core/runtime/topic_bus.h"
#include "core/runtime/framework_topics.h"
#include "flisp/msg/clock.h"
#include "flisp/msg/health.h"
#include "flisp/msg/log.h"

namespace flisp::core::runtime {

namespace {
constexpr auto kHealthPeriod = std::chrono::seconds(1);
// How often the lock-step loop looks for samples that arrived after its ack.
constexpr auto kLockstepPoll = std::chrono::milliseconds(2);
// How often a lock-step process announces itself until the first tick.
constexpr auto kReadyPeriod = std::chrono::milliseconds(100);
// How long a failing process waits for its last health sample (FAILED) to be
// acknowledged before it exits.
constexpr double kFailureReportTimeoutS = 1.0;

const ProcessSpec& find_process_or_throw(const Deployment& deployment, const std::string& name) {
  const ProcessSpec* spec = deployment.find_process(name);
  if (spec == nullptr) {
    std::string known;
    for (const auto& p : deployment.processes) known += (known.empty() ? "" : ", ") + p.name;
    throw ConfigError({deployment.file, 0, 0},
                      "no process named '" + name + "' in deployment '" + deployment.name +
                          "'; its processes: " + known);
  }
  return *spec;
}

// A process authenticates as its host (DDS Security, docs/security.md).
TransportSpec process_transport(const Deployment& d, const ProcessSpec& spec) {
  TransportSpec transport = d.transport;
  transport.security.identity = spec.host;
  return transport;
}

std::string participant_info(const ProcessSpec& spec) {
  return "host=" + spec.host + ";process=" + spec.name + ";pid=" + std::to_string(getpid());
}
}  // namespace

struct Process::Impl {
  Impl(const Deployment& d, const std::string& process_name)
      : deployment(d),
        spec(find_process_or_throw(d, process_name)),
        clock(d.clock.mode, test_clock_offset_from_environment()),
        logger(spec.host, spec.name, clock),
        dds(d.domain_id, process_transport(d, spec), d.name + "/" + spec.name, participant_info(spec)),
        bus(dds) {}

  void build();
  void health_loop();
  void publish_health(double period_s);
  void on_health(const ErasedMessage& message, const SampleSource& source);
  void clock_loop();
  void on_tick(const msg::ClockTick& tick);
  void wait_all_idle();
  void publish_ack(uint64_t step, uint64_t samples_received);
  void fail(const std::string& component, const std::string& what);
  void end(const std::string& component, const std::string& reason, int exit_status);
  void stop_threads_and_components();
  void delete_dds_entities();

  Deployment deployment;
  ProcessSpec spec;
  ProcessClock clock;
  // Before dds: the participant's discovery listener may log (type mismatch)
  // until the participant is deleted, so the logger must outlive it.
  ProcessLogger logger;
  DdsDomain dds;
  TopicBus bus;
  // After bus and dds: destroyed first, but only once no DDS reader is left to
  // deliver to them (Process::stop() deletes them, whether or not it started).
  std::vector<std::unique_ptr<ComponentHost>> components;
  TimerScheduler timers;
  // Every process writes these topics, so they go straight to DDS rather than
  // through the bus: a reader in this process then gets all processes' samples.
  std::unique_ptr<DdsWriter> health_writer;
  std::unique_ptr<DdsWriter> log_writer;
  std::unique_ptr<DdsWriter> ack_writer;
  // Every process's health, for the clock-skew check (volatile: another
  // process's history, stamped up to a period ago, would look skewed).
  std::unique_ptr<DdsReader> health_reader;
  ClockSkewMonitor clock_skew;

  std::mutex mutex;
  std::condition_variable wake;
  bool stop_requested = false;
  std::optional<int> end_status;  // of the first request_shutdown()
  std::string end_reason;
  bool running = false;
  std::atomic<bool> component_failed{false};
  bool failure_reported = false;  // the health sample saying FAILED was sent
  uint32_t health_seq = 0;        // health thread only
  std::deque<msg::ClockTick> ticks;
  std::atomic<uint64_t> acknowledged_step{0};
  std::thread health_thread;
  std::thread clock_thread;
};

void Process::Impl::build() {
  dds.set_type_mismatch_handler([this](const std::string& topic, const std::string& ours,
                                       const std::string& theirs, const std::string& remote) {
    logger.log("", LogLevel::kError,
               "type mismatch on topic '" + topic + "': " + remote + " uses " + theirs +
                   " but this process was built with " + ours +
                   "; they will not exchange data. Rebuild both from the same idl/.");
  });
  for (const ComponentSpec& component : spec.components) {
    ComponentHost::ProcessCallbacks callbacks{
        [this](const std::string& name, const std::string& what) { fail(name, what); },
        [this](const std::string& name, const std::string& reason, int exit_status) {
          end(name, reason, exit_status);
        }};
    components.push_back(
        std::make_unique<ComponentHost>(component, bus, clock, logger, std::move(callbacks)));
  }
  const QoS health_qos{Reliability::kReliable, Durability::kTransientLocal,
                       static_cast<uint32_t>(std::max<std::size_t>(1, components.size())),
                       WhenBusy::kQueue};
  health_writer = dds.create_writer(kHealthTopic, type_info<msg::ComponentHealth>(), health_qos);
  // Transient-local like ROS 2's /rosout: a monitor or recorder that joins
  // late still gets the recent lines (start-up errors above all).
  log_writer = dds.create_writer(kLogTopic, type_info<msg::LogRecord>(),
                                 {Reliability::kReliable, Durability::kTransientLocal, 100,
                                  WhenBusy::kQueue});
  health_reader = dds.create_reader(
      kHealthTopic, type_info<msg::ComponentHealth>(),
      {Reliability::kReliable, Durability::kVolatile, 16, WhenBusy::kQueue},
      [this](const ErasedMessage& message, const SampleSource& source) { on_health(message, source); });
  if (deployment.clock.mode != ClockMode::kReal) {
    bus.add_subscriber(deployment.clock.topic, type_info<msg::ClockTick>(),
                       {Reliability::kReliable, Durability::kTransientLocal, 64, WhenBusy::kQueue},
                       "process '" + spec.name + "' clock", [this](const ErasedMessage& message) {
                         std::lock_guard<std::mutex> lock(mutex);
                         ticks.push_back(*std::static_pointer_cast<const msg::ClockTick>(message));
                         wake.notify_all();
                       });
  }
  if (deployment.clock.mode == ClockMode::kLockstep) {
    ack_writer = dds.create_writer(kClockAckTopic, type_info<msg::ClockAck>(),
                                   {Reliability::kReliable, Durability::kVolatile, 64,
                                    WhenBusy::kQueue});
  }
  // Lock-step accounting counts component data only.
  for (const std::string& topic :
       {deployment.clock.topic, std::string(kClockAckTopic), std::string(kHealthTopic),
        std::string(kLogTopic)}) {
    bus.exclude_from_accounting(topic);
  }
  if (deployment.clock.mode == ClockMode::kLockstep) {
    bus.set_lockstep(clock);
    for (auto& component : components) component->executor().disable_inline();
  }
  bus.connect();
  logger.set_writer(log_writer.get());
  for (auto& component : components) {
    for (const auto& timer : component->timers()) {
      Executor* executor = &component->executor();
      const std::size_t index = timer.index;
      timers.add(timer.period_ns, [executor, index] { executor->post_timer(index); });
    }
  }
}

void Process::Impl::fail(const std::string& component, const std::string& what) {
  std::string type;
  for (const ComponentSpec& c : spec.components) {
    if (c.name == component) type = " (" + c.type + ")";
  }
  logger.log(component, LogLevel::kFatal,
             "component '" + component + "'" + type + " failed: " + what +
                 "; the process stops with exit status " + std::to_string(kExitComponentFailed) +
                 " (flisp launch restarts it with all its components)");
  component_failed = true;
  std::lock_guard<std::mutex> lock(mutex);
  wake.notify_all();  // the health loop reports it at once
}

// Another process's health sample: its source timestamp is that host's clock
// (publish_health), compared with ours on arrival.
void Process::Impl::on_health(const ErasedMessage& message, const SampleSource& source) {
  const auto& health = *std::static_pointer_cast<const msg::ComponentHealth>(message);
  if (health.pid() == static_cast<uint32_t>(getpid()) && health.process() == spec.name) return;
  const std::string from = "process '" + health.process() + "' on host '" + health.host() +
                           "' (pid " + std::to_string(health.pid()) + ")";
  const std::optional<ClockSkewChange> change =
      clock_skew.observe(from, source.source_time_ns, clock.system_now());
  if (!change) return;
  char skew[32];
  std::snprintf(skew, sizeof skew, "%.2f s", std::abs(change->skew_s));
  const std::string direction = change->skew_s > 0 ? "ahead of" : "behind";
  if (change->skewed) {
    logger.log("", LogLevel::kWarn,
               "clock skew: the clock of " + from + " is " + skew + " " + direction +
                   " this process's (host '" + spec.host + "'), from its health samples' source "
                   "timestamps; stamps between the two disagree by as much (message ages, "
                   "timeouts, pairing). Synchronise the hosts' clocks (chrony, PTP)");
  } else {
    logger.log("", LogLevel::kInfo,
               "clock skew: the clock of " + from + " is within " + skew + " of this process's "
               "again");
  }
}

void Process::Impl::end(const std::string& component, const std::string& reason,
                        int exit_status) {
  bool first = false;
  std::string first_reason;
  {
    std::lock_guard<std::mutex> lock(mutex);
    first = !end_status;
    if (first) {
      end_status = exit_status;
      end_reason = reason;
      wake.notify_all();
    } else {
      first_reason = end_reason;
    }
  }
  const std::string status_text = " (exit status " + std::to_string(exit_status) + ")";
  if (first) {
    logger.log(component, exit_status == 0 ? LogLevel::kInfo : LogLevel::kWarn,
               "ends the process: " + reason + status_text);
  } else {
    logger.log(component, LogLevel::kInfo,
               "asked again to end the process: " + reason + status_text +
                   "; ignored, it is already ending: " + first_reason);
  }
}

void Process::Impl::health_loop() {
  auto last = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex);
  while (running) {
    const bool report_failure = wake.wait_for(lock, kHealthPeriod, [this] {
      return !running || (component_failed && !failure_reported);
    }) && running;
    const auto now = std::chrono::steady_clock::now();
    const double period_s = std::chrono::duration<double>(now - last).count();
    last = now;
    lock.unlock();
    publish_health(period_s);
    // A failure is reported before wait() returns and the process exits: its
    // FAILED sample (component, what it threw) reaches the monitors first.
    if (report_failure) {
      log_writer->wait_for_acknowledgments(kFailureReportTimeoutS);  // the FATAL record
      health_writer->wait_for_acknowledgments(kFailureReportTimeoutS);
    }
    lock.lock();
    if (report_failure) {
      failure_reported = true;
      wake.notify_all();
    }
  }
}

void Process::Impl::publish_health(double period_s) {
  for (auto& component : components) {
    auto health = std::make_shared<msg::ComponentHealth>();
    health->header().stamp(to_msg_time(clock.now()));
    health->header().seq(health_seq++);
    health->host(spec.host);
    health->process(spec.name);
    health->pid(static_cast<uint32_t>(getpid()));
    component->fill_health(*health, deployment.transport.shared_memory, period_s);
    // This host's clock as the source timestamp in every clock mode (the
    // clock-skew check of other processes reads it), the test offset included.
    health_writer->write_at(health.get(), clock.system_now());
  }
}

// Until one pass finds every executor idle and no executor was given work
// meanwhile: a handler may give work to a component already passed (a chain
// back up the list), which would otherwise still run after the ack, and with
// the next tick's clock.
void Process::Impl::wait_all_idle() {
  const auto work_accepted = [this] {
    uint64_t sum = 0;
    for (auto& component : components) sum += component->executor().work_accepted();
    return sum;
  };
  for (uint64_t before = work_accepted();;) {
    for (auto& component : components) component->executor().wait_idle();
    const uint64_t after = work_accepted();
    if (after == before) return;
    before = after;
  }
}

void Process::Impl::publish_ack(uint64_t step, uint64_t samples_received) {
  auto ack = std::make_shared<msg::ClockAck>();
  ack->process(spec.name);
  ack->step(step);
  ack->samples_sent(bus.samples_sent());
  ack->samples_received(samples_received);
  ack_writer->write(ack.get());
  acknowledged_step = step;
}

void Process::Impl::on_tick(const msg::ClockTick& tick) {
  const TimeNs now = from_msg_time(tick.now());
  clock.set_simulated_now(now);
  timers.advance_to(now);
  bus.open_step(now);  // after the timers (lock-step: step_gate.h)
}

void Process::Impl::clock_loop() {
  uint64_t last_step = 0;
  uint64_t received_at_ack = 0;
  auto last_ready = std::chrono::steady_clock::now() - kReadyPeriod;
  std::unique_lock<std::mutex> lock(mutex);
  while (running) {
    wake.wait_for(lock, kLockstepPoll, [this] { return !running || !ticks.empty(); });
    if (!running) break;
    if (ack_writer != nullptr && last_step == 0 && ticks.empty()) {
      // Ready announcement (step 0): the clock source waits for every process.
      if (std::chrono::steady_clock::now() - last_ready >= kReadyPeriod) {
        last_ready = std::chrono::steady_clock::now();
        lock.unlock();
        publish_ack(0, bus.samples_received());
        lock.lock();
      }
      continue;
    }
    if (!ticks.empty()) {
      const msg::ClockTick tick = ticks.front();
      ticks.pop_front();
      lock.unlock();
      on_tick(tick);
      last_step = tick.step();
    } else if (ack_writer != nullptr && last_step > 0 &&
               bus.samples_received() != received_at_ack) {
      lock.unlock();  // samples from other processes arrived after our ack: re-acknowledge
    } else {
      continue;
    }
    if (ack_writer != nullptr) {
      // Read before waiting: a sample counts once queued, so every one in this
      // count has been handled when the wait ends (later ones: re-acknowledged).
      received_at_ack = bus.samples_received();
      wait_all_idle();
      publish_ack(last_step, received_at_ack);
    }
    lock.lock();
  }
}

Process::Process(const Deployment& deployment, const std::string& process_name)
    : impl_(std::make_unique<Impl>(deployment, process_name)) {
  try {
    impl_->build();
  } catch (...) {
    impl_->delete_dds_entities();  // before ~Impl destroys the components
    throw;
  }
}

Process::~Process() { stop(); }

void Process::start() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->running) return;
    impl_->running = true;
  }
  for (auto& component : impl_->components) component->start();
  if (impl_->deployment.clock.mode == ClockMode::kReal) {
    impl_->timers.start_real_time();
  } else {
    impl_->clock_thread = std::thread([this] { impl_->clock_loop(); });
  }
  impl_->health_thread = std::thread([this] { impl_->health_loop(); });
  impl_->logger.log("", LogLevel::kInfo,
                    "started " + std::to_string(impl_->components.size()) + " component(s) on domain " +
                        std::to_string(impl_->deployment.domain_id));
  if (impl_->clock.test_offset_ns() != 0) {
    impl_->logger.log("", LogLevel::kWarn,
                      std::string("test only: ") + kTestClockOffsetVariable + " shifts this "
                      "process's system time by " +
                          std::to_string(ns_to_seconds(impl_->clock.test_offset_ns())) + " s");
  }
}

void Process::Impl::stop_threads_and_components() {
  wake.notify_all();
  timers.stop();
  if (clock_thread.joinable()) clock_thread.join();
  if (health_thread.joinable()) health_thread.join();
  for (auto& component : components) component->stop();
}

void Process::Impl::delete_dds_entities() {
  logger.set_writer(nullptr);
  dds.set_type_mismatch_handler(nullptr);
  // Deleting a reader waits for its listener callbacks in flight; after this no
  // DDS thread calls into a component host.
  bus.disconnect();
  health_reader.reset();
  health_writer.reset();
  log_writer.reset();
  ack_writer.reset();
}

void Process::stop() {
  bool was_running = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    was_running = impl_->running;
    impl_->running = false;
  }
  if (was_running) impl_->stop_threads_and_components();
  // Also for a process that never started: its readers were created by the
  // constructor and deliver samples until deleted, so they must go before
  // ~Impl destroys the components (idempotent).
  impl_->delete_dds_entities();
}

void Process::request_stop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->stop_requested = true;
  impl_->wake.notify_all();
}

int Process::wait() {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  impl_->wake.wait(lock, [this] {
    return impl_->stop_requested || impl_->component_failed || impl_->end_status.has_value();
  });
  if (impl_->component_failed) {
    // The health loop reports it (at most its ack timeout); bounded in case
    // the process never started its health loop.
    impl_->wake.wait_for(lock, std::chrono::duration<double>(2.0 * kFailureReportTimeoutS),
                         [this] { return impl_->failure_reported || !impl_->running; });
    return kExitComponentFailed;
  }
  return impl_->end_status.value_or(0);
}

uint64_t Process::acknowledged_step() const { return impl_->acknowledged_step; }

std::map<std::string, double> Process::clock_skews() const {
  return impl_->clock_skew.estimates();
}

}  // namespace flisp::core::runtime

// core/sim_clock: the source of simulated time. Publishes flisp::msg::ClockTick
// every step_s of simulated time, paced at real_time_factor (0: as fast as
// the barrier allows). In lock-step mode it waits, before each next tick,
// until every listed process has finished the current step; with several
// processes it confirms that with a second tick at the same time (tick_loop()).
//
// Ports: output "clock" (remap it to the deployment's clock topic, default
// flisp/clock), input "clock_ack" (remap to flisp/clock_ack).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "components/sim_clock/lockstep_barrier.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/clock.h"

namespace flisp::sim_clock {

struct SimClockParams {
  double step_s = 0.01;
  double real_time_factor = 1.0;
  double start_time_s = 0.0;
  double duration_s = 0.0;
  std::vector<std::string> lockstep_processes;
  double ack_timeout_s = 5.0;

  void declare(core::ParameterDeclaration& d) {
    d.field("step_s", step_s, "simulated time per tick [s]").range(1e-6, 10.0);
    d.field("real_time_factor", real_time_factor,
            "simulated seconds per wall-clock second; 0 runs as fast as possible")
        .range(0.0, 1000.0);
    d.field("start_time_s", start_time_s, "simulated time of the first tick [s]").range(0.0, 1e9);
    d.field("duration_s", duration_s, "stop ticking after this much simulated time; 0 = never")
        .range(0.0, 1e9);
    d.field("lockstep_processes", lockstep_processes,
            "processes whose ClockAck each step waits for (lock-step mode); empty = free running");
    d.field("ack_timeout_s", ack_timeout_s,
            "wall-clock wait for acknowledgements before a step is forced, with a warning [s]")
        .range(0.01, 3600.0);
  }

  std::string validate() const {
    // Unpaced and unsynchronised, time would race ahead of every component
    // (each timer then fires late and far behind the clock); only the
    // lock-step barrier can set the pace of "as fast as possible".
    if (real_time_factor == 0.0 && lockstep_processes.empty()) {
      return "real_time_factor 0 (as fast as possible) needs lockstep_processes (and clock mode "
             "lockstep); without them give a factor > 0";
    }
    return "";
  }
};

class SimClock : public core::Component {
 public:
  explicit SimClock(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<SimClockParams>()),
        barrier_(params_.lockstep_processes) {
    // Transient-local: a process whose reader matches late still gets the tick.
    clock_out_ = declare_output<msg::ClockTick>(
        "clock", core::QoS{core::Reliability::kReliable, core::Durability::kTransientLocal, 1,
                           core::WhenBusy::kKeepLatest});
    declare_input<msg::ClockAck>(
        "clock_ack",
        [this](const core::MessagePtr<msg::ClockAck>& ack) {
          std::lock_guard<std::mutex> lock(mutex_);
          barrier_.acknowledge(ack->process(), ack->step(), ack->samples_sent(),
                               ack->samples_received());
          acked_.notify_all();
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 256,
                  core::WhenBusy::kQueue});
  }

  void start() override {
    running_ = true;
    thread_ = std::thread([this] { tick_loop(); });
  }

  void stop() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_ = false;
    }
    acked_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void tick_loop() {
    const auto wall_start = std::chrono::steady_clock::now();
    const core::TimeNs step_ns = core::seconds_to_ns(params_.step_s);
    const core::TimeNs start_ns = core::seconds_to_ns(params_.start_time_s);
    if (!params_.lockstep_processes.empty() && !wait_for_processes()) return;
    uint64_t tick = 0;  // ticks published, confirmations included
    for (int64_t index = 0;; ++index) {
      const core::TimeNs elapsed_ns = index * step_ns;
      if (params_.duration_s > 0.0 && elapsed_ns > core::seconds_to_ns(params_.duration_s)) break;
      if (params_.real_time_factor > 0.0) {
        std::unique_lock<std::mutex> lock(mutex_);
        const auto due = wall_start + std::chrono::nanoseconds(static_cast<int64_t>(
                                          static_cast<double>(elapsed_ns) / params_.real_time_factor));
        if (acked_.wait_until(lock, due, [this] { return !running_; })) return;
      }
      const core::TimeNs now = start_ns + elapsed_ns;
      std::optional<Wave> wave = publish(now, ++tick);
      if (!wave) return;
      // Across processes the latest acknowledgements can balance while a step
      // is not done: a process that got a sample after its ack may have sent
      // samples that others have received and acknowledged, standing in for
      // ones still in flight, while its own new ack is on its way. So the clock
      // asks again, at the same time (no timer falls due; each process answers
      // once idle), until the samples sent by the second answers are those
      // received by the first: then nothing was in flight nor running when the
      // first were all in (Mattern's four-counter termination test).
      while (params_.lockstep_processes.size() > 1 && wave->done) {
        const std::optional<Wave> next = publish(now, ++tick);
        if (!next) return;
        if (next->done && next->sent == wave->received) break;
        wave = next;
      }
    }
    log().info("simulated duration reached; no more ticks");
  }

  // The acknowledgements a tick's barrier ended with: done, or forced.
  struct Wave {
    bool done = true;
    uint64_t sent = 0;
    uint64_t received = 0;
  };

  // Publishes a tick; in lock-step waits for its barrier. Nothing when stopping.
  std::optional<Wave> publish(core::TimeNs now, uint64_t tick) {
    msg::ClockTick message;
    message.now(core::to_msg_time(now));
    message.step(tick);
    clock_out_.publish(message);
    if (params_.lockstep_processes.empty()) return Wave{};
    return wait_for_barrier(tick, now);
  }

  // Before the first tick: every lock-step process has announced itself
  // (ClockAck step 0). False when stopping.
  bool wait_for_processes() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (running_ && !barrier_.complete(0)) {
      if (!acked_.wait_for(lock, std::chrono::duration<double>(params_.ack_timeout_s),
                           [&] { return !running_ || barrier_.complete(0); })) {
        std::string missing;
        for (const auto& p : barrier_.missing(0)) missing += " " + p;
        log().warn("waiting for lock-step processes to appear:" + missing);
      }
    }
    return running_;
  }

  // Nothing when stopping.
  std::optional<Wave> wait_for_barrier(uint64_t tick, core::TimeNs sim_now) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool done = acked_.wait_for(
        lock, std::chrono::duration<double>(params_.ack_timeout_s),
        [&] { return !running_ || barrier_.complete(tick); });
    if (!running_) return std::nullopt;
    const Wave wave{done, barrier_.samples_sent(), barrier_.samples_received()};
    if (!done) {
      ++forced_steps_;
      // One line per second of wall time at most: a short ack timeout forces
      // every step, and a line per step would drown everything else.
      const auto now = std::chrono::steady_clock::now();
      if (now - last_forced_report_ >= std::chrono::seconds(1)) {
        std::string missing;
        for (const auto& p : barrier_.missing(tick)) missing += " " + p;
        log().warn(core::cat("tick ", tick, " (t = ", core::ns_to_seconds(sim_now), " s) forced after ",
                             params_.ack_timeout_s,
                             " s: not acknowledged by", missing.empty() ? " (none)" : missing,
                             "; samples in flight: ", barrier_.in_flight(), " (", forced_steps_,
                             " steps forced so far)"));
        last_forced_report_ = now;
      }
    }
    return wave;
  }

  SimClockParams params_;
  LockstepBarrier barrier_;
  core::Output<msg::ClockTick> clock_out_;
  std::mutex mutex_;
  std::condition_variable acked_;
  bool running_ = false;
  uint64_t forced_steps_ = 0;
  std::chrono::steady_clock::time_point last_forced_report_{};
  std::thread thread_;
};

}  // namespace flisp::sim_clock

FLISP_REGISTER_COMPONENT("core/sim_clock", flisp::sim_clock::SimClock,
                         "publishes simulated time; in lock-step mode waits for every process")

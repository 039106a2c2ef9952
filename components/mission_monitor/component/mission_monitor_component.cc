// mission/monitor: watches a closed-loop simulated mission (docs/mission.md):
// prints its progress about once a second, ends it (request_shutdown) when the
// UGV reached the end of the tunnel, the time is up or the UGV stalled, and
// prints and writes a summary when it stops. It only reads: none of its
// outputs exist. The statistics live in flisp_mission_monitor; this file
// turns messages into its calls.
#include <chrono>
#include <cstdint>
#include <iostream>
#include <optional>

#include "components/mission_monitor/component/monitor_messages.h"
#include "components/mission_monitor/component/monitor_params.h"
#include "components/mission_monitor/component/summary_file.h"
#include "components/mission_monitor/component/terminal.h"
#include "components/mission_monitor/mission_end.h"
#include "components/mission_monitor/mission_facts.h"
#include "components/mission_monitor/mission_record.h"
#include "components/mission_monitor/progress_line.h"
#include "components/mission_monitor/summary_json.h"
#include "components/mission_monitor/summary_text.h"
#include "components/sim_world/config/world_parameter.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/errors.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/health.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/velocity.h"

namespace flisp::mission {

namespace {

constexpr const char* kType = "mission/monitor";
// Simulated time between checks of the end rule (and of the wall clock for the display).
constexpr double kCheckPeriod_s = 0.1;

// Every input queues: the monitor is cheap, and a statistic must not depend on
// whether it was busy. Volatile, so that it connects to every writer.
constexpr core::QoS queue(uint32_t depth) {
  return {core::Reliability::kReliable, core::Durability::kVolatile, depth, core::WhenBusy::kQueue};
}

using SteadyClock = std::chrono::steady_clock;

}  // namespace

class MissionMonitor : public core::Component {
 public:
  explicit MissionMonitor(core::ComponentContext& context)
      : Component(context),
        params_(read_params()),
        world_(sim::load_world_parameter(kType, params_.world)),
        record_(params_.record, world_),
        end_(params_.end, world_.end_station_m(), travel_direction(world_.ugv_start.heading_rad)),
        terminal_(stdout_is_terminal()) {
    if (params_.end.margin_m >= world_.end_station_m()) {
      throw core::ConfigError({}, core::cat(kType, ": parameter 'end.margin_m' = ",
                                            params_.end.margin_m, " is not shorter than world '",
                                            world_.name, "' (", world_.end_station_m(), " m)"));
    }
    if (!params_.summary_path.empty()) {
      const std::string problem = unwritable_reason(params_.summary_path);
      if (!problem.empty()) {
        throw core::ConfigError({}, std::string(kType) + ": parameter 'summary.path' = " +
                                        params_.summary_path + ": " + problem);
      }
    }
    declare_input<msg::TunnelProgress>(
        "progress",
        [this](const core::MessagePtr<msg::TunnelProgress>& m) {
          if (ended_) return;
          record_.progress(m->station());
          end_.progress(seconds_of(m->header()), m->station());
        },
        queue(20));
    declare_input<msg::Odometry>(
        "ugv_truth",
        [this](const core::MessagePtr<msg::Odometry>& m) {
          if (ended_) return;
          record_.ugv_pose(seconds_of(m->header()), position_of(*m), speed_of(*m));
          record_.ugv_tilt(tilt_of(*m));
        },
        queue(200));
    declare_input<msg::Odometry>(
        "uav_truth",
        [this](const core::MessagePtr<msg::Odometry>& m) {
          if (!ended_) record_.uav_pose(seconds_of(m->header()), position_of(*m));
        },
        queue(200));
    for (const Vehicle v : {Vehicle::kUgv, Vehicle::kUav}) {
      const std::string prefix = to_string(v);
      declare_input<msg::PlannerStatus>(
          prefix + "_status",
          [this, v](const core::MessagePtr<msg::PlannerStatus>& m) {
            if (!ended_) {
              record_.planner_status(v, cycle_state_of(m->state()), m->total_duration(),
                                     m->reason());
            }
          },
          queue(50));
      declare_input<msg::Path>(
          prefix + "_path",
          [this, v](const core::MessagePtr<msg::Path>& m) {
            if (!ended_) record_.planned_path(v, points_of(*m));
          },
          queue(20));
      declare_input<msg::VelocitySetpoint>(
          prefix + "_setpoint",
          [this, v](const core::MessagePtr<msg::VelocitySetpoint>& m) {
            if (!ended_) record_.setpoint(v, seconds_of(m->header()), m->hold(), m->reason());
          },
          queue(50));
      declare_input<msg::Collision>(
          prefix + "_collision",
          [this, v](const core::MessagePtr<msg::Collision>& m) {
            if (ended_) return;
            const msg::Vector3& p = m->point();
            record_.collision({seconds_of(m->header()), v, m->obstacle(),
                               Eigen::Vector3d(p.x(), p.y(), p.z()), m->penetration()});
          },
          queue(32));
    }
    declare_input<msg::ComponentHealth>(
        "health",
        [this](const core::MessagePtr<msg::ComponentHealth>& m) {
          if (!ended_) record_.health(m->process(), m->component_name(), m->cpu_fraction());
        },
        queue(200));
    declare_timer("check", kCheckPeriod_s, [this] { check(); });
  }

  void start() override {
    log().info(core::cat("watching the mission in world '", world_.name, "' to station ",
                         end_.end_station_m(), " m",
                         params_.summary_path.empty() ? std::string()
                                                      : "; summary to " + params_.summary_path));
  }

  void stop() override {
    if (!ended_) {
      end_mission(MissionOutcome{EndReason::kInterrupted, 0,
                                 "the process was stopped before the mission ended"});
    }
    std::cout << summary_text(record_, facts_) << std::flush;
    if (params_.summary_path.empty()) return;
    try {
      write_summary_file(params_.summary_path, summary_json(record_, facts_).render());
      log().info("summary written to " + params_.summary_path);
    } catch (const std::exception& error) {
      log().error(error.what());
    }
  }

 private:
  // The `summary.listed` parameter sizes the record's lists.
  MonitorParams read_params() {
    MonitorParams params = declare_parameters<MonitorParams>();
    params.record.listed = params.summary_listed;
    return params;
  }

  double sim_elapsed_s() const { return clock().now_seconds() - end_.start_s(); }
  double wall_elapsed_s() const {
    return std::chrono::duration<double>(SteadyClock::now() - wall_start_).count();
  }

  void check() {
    if (ended_) return;
    if (!end_.started()) {
      end_.start(clock().now_seconds());
      wall_start_ = SteadyClock::now();
      last_line_ = wall_start_;
    }
    if (const std::optional<MissionOutcome> outcome = end_.check(clock().now_seconds())) {
      end_mission(*outcome);
      request_shutdown(outcome->text, outcome->exit_status);
      return;
    }
    const auto now = SteadyClock::now();
    if (std::chrono::duration<double>(now - last_line_).count() >= params_.display_period_s) {
      last_line_ = now;
      show_line();
    }
  }

  void show_line() {
    const ProgressView view =
        progress_view(record_, end_, sim_elapsed_s(), wall_elapsed_s());
    if (terminal_) {
      std::cout << "\r" << progress_line(view, stdout_columns()) << "\x1b[K" << std::flush;
    } else {
      std::cout << progress_line(view, 0) << std::endl;
    }
    line_shown_ = true;
  }

  // Freezes the record: what arrives between here and stop() is not counted.
  // Ends the redrawn line, so that what follows starts on a line of its own.
  void end_mission(const MissionOutcome& outcome) {
    ended_ = true;
    if (terminal_ && line_shown_) std::cout << std::endl;
    facts_.world_name = world_.name;
    facts_.world_file = params_.world;
    facts_.world_length_m = world_.end_station_m();
    facts_.end_station_m = end_.end_station_m();
    facts_.direction = end_.direction();
    facts_.outcome = outcome;
    facts_.sim_s = end_.started() ? sim_elapsed_s() : 0.0;
    facts_.wall_s = end_.started() ? wall_elapsed_s() : 0.0;
  }

  MonitorParams params_;
  sim::World world_;
  MissionRecord record_;
  MissionEnd end_;
  bool terminal_;
  bool ended_ = false;
  bool line_shown_ = false;
  MissionFacts facts_;
  SteadyClock::time_point wall_start_;
  SteadyClock::time_point last_line_;
};

FLISP_REGISTER_COMPONENT("mission/monitor", MissionMonitor,
                         "watches a simulated mission: progress, end, summary (JSON)")

}  // namespace flisp::mission

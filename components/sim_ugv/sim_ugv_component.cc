// sim/ugv: the simulated UGV of the tunnel simulator, a thin adapter around
// UgvModel, ImuModel and WheelOdometry. One physics step per IMU sample, on
// the clock's grid (simulated and lock-step clocks make runs repeat); each
// step uses the newest velocity setpoint stamped strictly before it
// (core/stamped_history.h). Ground truth goes to its own topics and is never
// for planners. docs/components/sim_ugv.md.
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "components/sim_ugv/centreline_ahead.h"
#include "components/sim_ugv/rate_divider.h"
#include "components/sim_ugv/sim_ugv_params.h"
#include "components/sim_ugv/simulated_ugv.h"
#include "components/sim_ugv/start_pose.h"
#include "components/sim_ugv/terrain.h"
#include "components/sim_ugv/ugv_messages.h"
#include "components/sim_world/config/world_parameter.h"
#include "components/sim_world/world_queries.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"

namespace flisp::sim {
namespace {

// Streams read by other components' histories, or by remote readers at up to
// the IMU rate: queue rather than keep only the latest.
constexpr core::QoS kStreamQoS{core::Reliability::kReliable, core::Durability::kVolatile, 200,
                               core::WhenBusy::kQueue};
constexpr core::QoS kEventQoS{core::Reliability::kReliable, core::Durability::kVolatile, 32,
                              core::WhenBusy::kQueue};

PlanPose start_pose(const SimUgvParams& params, const WorldQueries& world) {
  StartPose start = world.world().ugv_start;
  if (params.start_override) {
    start.station_m = params.start_station_m;
    start.lateral_m = params.start_lateral_m;
    start.heading_rad = params.start_heading_rad;
    if (start.station_m > world.world().end_station_m()) {
      std::ostringstream text;
      text << "sim/ugv: parameter 'start.station_m' = " << start.station_m
           << ": beyond the end of the tunnel at " << world.world().end_station_m() << " m";
      throw core::ConfigError({}, text.str());
    }
  }
  return plan_pose_of(world, start);
}

}  // namespace

class SimUgv : public core::Component {
 public:
  explicit SimUgv(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<SimUgvParams>()),
        world_(WorldQueries(load_world_parameter("sim/ugv", params_.world))),
        terrain_(world_),
        start_(start_pose(params_, world_)),
        frames_{params_.world_frame, params_.odom_frame, params_.base_frame, params_.imu_frame},
        commands_(64),
        ground_truth_rate_(params_.ground_truth_rate_hz, params_.imu_rate_hz),
        odometry_rate_(params_.odometry_rate_hz, params_.imu_rate_hz),
        progress_rate_(params_.progress_rate_hz, params_.imu_rate_hz),
        centreline_rate_(params_.centreline_rate_hz, params_.imu_rate_hz) {
    ground_truth_out_ = declare_output<msg::Odometry>("ground_truth", kStreamQoS);
    odometry_out_ = declare_output<msg::Odometry>("odometry", kStreamQoS);
    imu_out_ = declare_output<msg::Imu>("imu", kStreamQoS);
    progress_out_ = declare_output<msg::TunnelProgress>("progress");
    centreline_out_ = declare_output<msg::Path>("centreline");
    collision_out_ = declare_output<msg::Collision>("collision", kEventQoS);
    declare_input<msg::VelocitySetpoint>(
        "cmd_vel", [this](const core::MessagePtr<msg::VelocitySetpoint>& m) { receive(m); },
        kStreamQoS);
    declare_timer("physics", 1.0 / params_.imu_rate_hz, [this] { advance(); });
  }

 private:
  void receive(const core::MessagePtr<msg::VelocitySetpoint>& setpoint) {
    const std::string frame = setpoint->header().frame_id().to_string();
    if (!frame.empty() && frame != frames_.base) {
      if (!warned_frame_)
        log().warn("cmd_vel in frame '" + frame + "' ignored: only '" + frames_.base +
                   "' (FLU) is understood");
      warned_frame_ = true;
      return;
    }
    commands_.add(setpoint);
  }

  core::TimeNs step_time(uint64_t step) const {
    return origin_ + std::llround(static_cast<double>(step) * 1e9 / params_.imu_rate_hz);
  }

  // Runs every physics step due by now; the first call places the vehicle.
  void advance() {
    const core::TimeNs now = clock().now();
    if (!ugv_) {
      origin_ = now;
      ugv_.emplace(params_.model, params_.mount(), params_.imu, params_.odometry, terrain_,
                   start_.x_m, start_.y_m, start_.yaw_rad, core::ns_to_seconds(now));
      publish(0, now, std::nullopt);
      return;
    }
    // After a stall of more than a second (real time), skip ahead rather than
    // replay it all at once.
    if (now - step_time(step_) > core::seconds_to_ns(1.0)) {
      log().warn("physics fell behind by more than 1 s; skipping ahead");
      origin_ += now - step_time(step_);
    }
    while (step_time(step_ + 1) <= now) physics_step();
  }

  void physics_step() {
    const core::TimeNs before = step_time(step_);
    const core::TimeNs at = step_time(++step_);
    const double dt = core::ns_to_seconds(at - before);
    if (const auto setpoint = commands_.latest_before(at); setpoint && setpoint != applied_) {
      ugv_->command(to_command(*setpoint));
      applied_ = setpoint;
    }
    const SimulatedUgv::Step result = ugv_->step(dt);
    // The IMU's reading describes the previous pose (imu_model.h), and is stamped so.
    imu_out_.publish(imu_message(result.imu, params_.imu, before, frames_.imu));
    publish(step_, at, result.collision);
  }

  // Everything but the IMU, for the pose at step `step` (time `at`).
  void publish(uint64_t step, core::TimeNs at, const std::optional<UgvCollision>& collision) {
    if (collision) collision_out_.publish(collision_message(*collision, at, frames_));
    if (ground_truth_rate_.due(step)) {
      ground_truth_out_.publish(ground_truth_message(ugv_->vehicle(), at, frames_));
    }
    if (odometry_rate_.due(step)) {
      odometry_out_.publish(odometry_message(ugv_->odometry(), at, frames_));
    }
    const UgvState& state = ugv_->vehicle().state();
    const bool progress_due = progress_rate_.due(step);
    const bool centreline_due = centreline_rate_.due(step);
    if (!progress_due && !centreline_due) return;
    const TunnelCoordinates where = world_.locate(state.position);
    if (progress_due) {
      progress_out_.publish(
          progress_message(where, state.yaw_rad, world_.world().end_station_m(), at, frames_));
    }
    if (centreline_due) {
      const bool forward = std::cos(state.yaw_rad - where.heading_rad) >= 0.0;
      centreline_out_.publish(centreline_message(
          centreline_ahead(world_, where.station_m, forward, params_.centreline_ahead_m,
                           params_.centreline_spacing_m),
          params_.centreline_ahead_m, at, frames_));
    }
  }

  SimUgvParams params_;
  WorldQueries world_;
  WorldTerrain terrain_;
  PlanPose start_;
  Frames frames_;
  core::StampedHistory<msg::VelocitySetpoint> commands_;
  core::MessagePtr<msg::VelocitySetpoint> applied_;
  RateDivider ground_truth_rate_;
  RateDivider odometry_rate_;
  RateDivider progress_rate_;
  RateDivider centreline_rate_;
  std::optional<SimulatedUgv> ugv_;
  core::TimeNs origin_ = 0;
  uint64_t step_ = 0;
  bool warned_frame_ = false;
  core::Output<msg::Odometry> ground_truth_out_;
  core::Output<msg::Odometry> odometry_out_;
  core::Output<msg::Imu> imu_out_;
  core::Output<msg::TunnelProgress> progress_out_;
  core::Output<msg::Path> centreline_out_;
  core::Output<msg::Collision> collision_out_;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/ugv", flisp::sim::SimUgv,
                         "simulated UGV on the tunnel floor: ground truth, IMU, odometry")

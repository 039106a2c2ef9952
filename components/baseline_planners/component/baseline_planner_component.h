// The component both baselines share (ugv/astar_planner, ugv/rrt_planner): the
// ports, pairing, staleness and messages of ugv/flisp_planner
// (components/ugv_planner/component/flisp_planner_component.cc), so a deployment
// swaps planners by changing `type:` (and the parameters). Each LiDAR cloud is
// paired with the IMU sample nearest in stamp (within max_skew_s) and planned on;
// every planned frame gives one path and one status (stages "convert",
// "rasterization", "inflation", "search"). docs/components/baseline_planners.md.
//
// Planner: a struct with `Params` (the library's parameters, validate()),
// `static constexpr const char* kName` (status.planner), `declare(d, params)` and
// `plan(view, specific_force, params)` returning a BaselinePlan.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "components/baseline_planners/baseline_plan.h"
#include "components/baseline_planners/component/baseline_messages.h"
#include "components/ugv_planner/component/cloud_adapter.h"
#include "components/ugv_planner/component/plan_messages.h"
#include "core/component.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::baseline {

template <class Planner>
struct BaselineComponentParams {
  double max_skew_s = 0.05;
  double stale_input_timeout_s = 0.5;
  double stale_publish_period_s = 0.1;
  double imu_roll_rad = 0.0;
  double imu_pitch_rad = 0.0;
  double imu_yaw_rad = 0.0;
  typename Planner::Params planner;

  void declare(core::ParameterDeclaration& d) {
    d.field("max_skew_s", max_skew_s,
            "largest |cloud stamp - IMU stamp| of a pair; clouds without an IMU sample that "
            "close are not planned on [s]")
        .range(0.001, 1.0);
    d.field("stale_input_timeout_s", stale_input_timeout_s,
            "no plan published for longer than this: stale-input status and an empty invalid "
            "path [s]")
        .range(0.01, 60.0);
    d.field("stale_publish_period_s", stale_publish_period_s,
            "how often staleness is checked, and the stale status and path republished [s]")
        .range(0.01, 10.0);
    d.field("lidar_from_imu.roll_rad", imu_roll_rad,
            "IMU mounting: roll of the IMU frame in the LiDAR frame, R = Rz(yaw) Ry(pitch) "
            "Rx(roll) [rad]")
        .range(-3.1416, 3.1416);
    d.field("lidar_from_imu.pitch_rad", imu_pitch_rad, "IMU mounting: pitch, as roll_rad [rad]")
        .range(-3.1416, 3.1416);
    d.field("lidar_from_imu.yaw_rad", imu_yaw_rad, "IMU mounting: yaw, as roll_rad [rad]")
        .range(-3.1416, 3.1416);
    Planner::declare(d, planner);
  }
  std::string validate() const { return planner.validate(); }

  Eigen::Matrix3d lidar_from_imu() const {
    return (Eigen::AngleAxisd(imu_yaw_rad, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(imu_pitch_rad, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(imu_roll_rad, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
};

template <class Planner>
class BaselinePlannerComponent : public core::Component {
 public:
  // ugv/flisp_planner's QoS: clouds best effort, the newest two kept; IMU the
  // synchroniser's default queue (reliable, 200 samples).
  static constexpr core::QoS kCloudQoS{core::Reliability::kBestEffort, core::Durability::kVolatile,
                                       2, core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                      core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kStatusQoS{core::Reliability::kReliable, core::Durability::kVolatile,
                                        10, core::WhenBusy::kKeepLatest};

  explicit BaselinePlannerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<BaselineComponentParams<Planner>>()),
        lidar_from_imu_(params_.lidar_from_imu()) {
    path_out_ = declare_output<msg::Path>("path", kPathQoS);
    status_out_ = declare_output<msg::PlannerStatus>("status", kStatusQoS);
    sync_ = declare_synchronized_inputs<msg::PointCloud, msg::Imu>(
        "cloud", "imu", params_.max_skew_s,
        [this](const core::MessagePtr<msg::PointCloud>& cloud,
               const core::MessagePtr<msg::Imu>& imu) { on_pair(*cloud, *imu); },
        kCloudQoS);
    declare_timer("stale_check", params_.stale_publish_period_s, [this] { check_stale(); });
  }

  void start() override {
    log().info(core::cat(Planner::kName, " planner on clouds paired with IMU samples within ",
                         params_.max_skew_s, " s; stale after ", params_.stale_input_timeout_s,
                         " s without a plan"));
  }

 private:
  using SteadyClock = std::chrono::steady_clock;

  void on_pair(const msg::PointCloud& cloud, const msg::Imu& imu) {
    const auto started = SteadyClock::now();
    frame_id_ = cloud.header().frame_id();
    msg::Header header;
    header.stamp(cloud.header().stamp());
    header.frame_id(cloud.header().frame_id());

    ugv::StageTimings timings;
    ugv::CloudView view;
    std::string cloud_problem;
    {
      ugv::ScopedStageTimer timer(timings, "convert");
      cloud_problem = adapter_.view_of(cloud, view);
    }
    const auto& a = imu.linear_acceleration();
    const Eigen::Vector3d specific_force = lidar_from_imu_ * Eigen::Vector3d(a.x(), a.y(), a.z());
    if (!cloud_problem.empty()) {
      return publish_without_path(header, msg::PLANNER_INVALID_INPUT, "cloud: " + cloud_problem,
                                  seconds_since(started), timings);
    }
    BaselinePlan plan;
    try {
      plan = Planner::plan(view, specific_force, params_.planner);
    } catch (const std::exception& error) {  // a planner defect, not bad input
      return publish_without_path(header, msg::PLANNER_FAILED,
                                  std::string("the planner threw: ") + error.what(),
                                  seconds_since(started), timings);
    }
    timings.insert(timings.end(), plan.timings.begin(), plan.timings.end());
    const msg::PlannerState state = ugv::planner_state_of(plan.status);
    path_out_.publish(make_baseline_path(plan, header, specific_force));
    status_out_.publish(make_baseline_status(Planner::kName, header, state, plan.reason,
                                             seconds_since(started), timings));
    planned(state, plan.reason);
  }

  void publish_without_path(const msg::Header& header, msg::PlannerState state,
                            const std::string& reason, double total_s,
                            const ugv::StageTimings& timings) {
    path_out_.publish(ugv::make_empty_path(header, ugv::path_status_of(state), reason));
    status_out_.publish(
        make_baseline_status(Planner::kName, header, state, reason, total_s, timings));
    planned(state, reason);
  }

  // After a frame's path and status: the staleness watch restarts from now (the
  // end of planning: an Informed RRT* frame may take seconds), and the state is logged.
  void planned(msg::PlannerState state, const std::string& reason) {
    last_plan_ns_ = clock().now();
    unmatched_at_last_plan_ = sync_->unmatched();
    note_state(state, reason);
  }

  // Timer: no plan published for stale_input_timeout_s (since the last one, or
  // since the first check) -> stale-input status and path, each period.
  void check_stale() {
    const core::TimeNs now = clock().now();
    if (!watch_start_ns_) watch_start_ns_ = now;
    const core::TimeNs since = last_plan_ns_ ? *last_plan_ns_ : *watch_start_ns_;
    const double quiet_s = core::ns_to_seconds(now - since);
    if (quiet_s <= params_.stale_input_timeout_s) return;
    std::string reason =
        core::cat("no cloud paired with an IMU sample within max_skew_s = ", params_.max_skew_s,
                  " s for ", quiet_s, " s", last_plan_ns_ ? "" : " (none since start)");
    const std::uint64_t unmatched = sync_->unmatched() - unmatched_at_last_plan_;
    if (unmatched > 0 || sync_->pending() > 0) {
      reason +=
          core::cat(": ", unmatched, unmatched == 1 ? " cloud" : " clouds",
                    " without an IMU sample that close, ", sync_->pending(), " waiting for one");
    } else {
      reason += ": no clouds arrived";
    }
    msg::Header header;
    header.stamp(core::to_msg_time(now));
    header.frame_id(frame_id_);
    path_out_.publish(ugv::make_empty_path(header, msg::PATH_INVALID, reason));
    status_out_.publish(
        make_baseline_status(Planner::kName, header, msg::PLANNER_STALE_INPUT, reason, 0.0, {}));
    note_state(msg::PLANNER_STALE_INPUT, reason);
  }

  // Logs when the state changes (not every frame).
  void note_state(msg::PlannerState state, const std::string& reason) {
    if (state_ && *state_ == state) return;
    const std::string text =
        core::cat(Planner::kName, " planner ", ugv::to_string(state), ": ", reason);
    if (state == msg::PLANNER_OK) {
      log().info(text);
    } else if (state == msg::PLANNER_FAILED) {
      log().error(text);
    } else {
      log().warn(text);
    }
    state_ = state;
  }

  static double seconds_since(SteadyClock::time_point start) {
    return std::chrono::duration<double>(SteadyClock::now() - start).count();
  }

  BaselineComponentParams<Planner> params_;
  Eigen::Matrix3d lidar_from_imu_;
  ugv::CloudAdapter adapter_;
  core::Output<msg::Path> path_out_;
  core::Output<msg::PlannerStatus> status_out_;
  std::shared_ptr<core::NearestStampSync<msg::PointCloud, msg::Imu>> sync_;
  std::optional<core::TimeNs> last_plan_ns_;
  std::optional<core::TimeNs> watch_start_ns_;
  std::uint64_t unmatched_at_last_plan_ = 0;
  std::string frame_id_;
  std::optional<msg::PlannerState> state_;
};

}  // namespace flisp::baseline

// ugv/flisp_planner: the FLISP UGV planner (components/ugv_planner) as a
// component. Each LiDAR cloud is paired with the IMU sample nearest in stamp
// (within max_skew_s); the pair is planned on, and every planned frame gives one
// path, one centreline (the tunnel's, before obstacle avoidance) and one status.
// When no pair has been planned for stale_input_timeout_s, a timer publishes a
// stale-input status and an empty invalid path and centreline instead, so the
// vehicle stops rather than follow an old path. docs/components/ugv_planner.md.
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/component/cloud_adapter.h"
#include "components/ugv_planner/component/detection_messages.h"
#include "components/ugv_planner/component/plan_messages.h"
#include "components/ugv_planner/config/ugv_planner_config.h"
#include "components/ugv_planner/gravity_filter.h"
#include "components/ugv_planner/ugv_planner.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::ugv {

struct FlispPlannerParams {
  double max_skew_s = 0.05;
  double stale_input_timeout_s = 0.5;
  double stale_publish_period_s = 0.1;
  double imu_timeout_s = 0.3;
  double imu_outage_limit_s = 10.0;
  double imu_roll_rad = 0.0;
  double imu_pitch_rad = 0.0;
  double imu_yaw_rad = 0.0;
  GravityFilterParams imu_filter;
  UgvPlannerParams planner;

  void declare(core::ParameterDeclaration& d) {
    d.field("max_skew_s", max_skew_s,
            "largest |cloud stamp - IMU stamp| of a pair; clouds without an IMU sample that "
            "close are not planned on [s]")
        .range(0.001, 1.0);
    d.field("stale_input_timeout_s", stale_input_timeout_s,
            "no pair planned for longer than this: stale-input status and an empty invalid "
            "path [s]")
        .range(0.01, 60.0);
    d.field("stale_publish_period_s", stale_publish_period_s,
            "how often staleness is checked, and the stale status and path republished [s]")
        .range(0.01, 10.0);
    d.field("imu_timeout_s", imu_timeout_s,
            "a cloud stamped this long after the last IMU sample: the IMU has stopped, and "
            "the cloud is planned on with the gravity filter's last estimate, DEGRADED [s]")
        .range(0.01, 10.0);
    d.field("imu_outage_limit_s", imu_outage_limit_s,
            "how long after the last IMU sample clouds are still planned on that way; after "
            "it, none is (stale input) [s]")
        .range(0.0, 600.0);
    d.field("lidar_from_imu.roll_rad", imu_roll_rad,
            "IMU mounting: roll of the IMU frame in the LiDAR frame, R = Rz(yaw) Ry(pitch) "
            "Rx(roll) [rad]")
        .range(-3.1416, 3.1416);
    d.field("lidar_from_imu.pitch_rad", imu_pitch_rad, "IMU mounting: pitch, as roll_rad [rad]")
        .range(-3.1416, 3.1416);
    d.field("lidar_from_imu.yaw_rad", imu_yaw_rad, "IMU mounting: yaw, as roll_rad [rad]")
        .range(-3.1416, 3.1416);
    d.field("imu_filter.time_constant_s", imu_filter.time_constant_s,
            "gravity from the IMU: the accelerometer corrects the gyro-carried up direction "
            "with this time constant; 0: each sample's specific force as it is [s]")
        .range(0.0, 1000.0);
    d.field("imu_filter.bias_time_constant_s", imu_filter.bias_time_constant_s,
            "gravity from the IMU: the gyro bias estimate's time constant [s]")
        .range(0.001, 1e6);
    d.field("imu_filter.max_gap_s", imu_filter.max_gap_s,
            "gravity from the IMU: a longer gap between samples restarts the filter [s]")
        .range(0.001, 60.0);
    declare_ugv_planner_params(d, planner);
  }
  std::string validate() const {
    const std::string filter = imu_filter.validate();
    return filter.empty() ? planner.validate() : filter;
  }

  Eigen::Matrix3d lidar_from_imu() const {
    return (Eigen::AngleAxisd(imu_yaw_rad, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(imu_pitch_rad, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(imu_roll_rad, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
};

class FlispPlannerComponent : public core::Component {
 public:
  // Clouds: best effort (connects to any writer), the newest two kept; IMU: the
  // synchroniser's default queue (reliable, 200 samples).
  static constexpr core::QoS kCloudQoS{core::Reliability::kBestEffort,
                                       core::Durability::kVolatile, 2,
                                       core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile,
                                      1, core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kStatusQoS{core::Reliability::kReliable,
                                        core::Durability::kVolatile, 10,
                                        core::WhenBusy::kKeepLatest};

  explicit FlispPlannerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<FlispPlannerParams>()),
        lidar_from_imu_(params_.lidar_from_imu()),
        gravity_(params_.imu_filter),
        planner_(params_.planner) {
    path_out_ = declare_output<msg::Path>("path", kPathQoS);
    centreline_out_ = declare_output<msg::Path>("centreline", kPathQoS);
    status_out_ = declare_output<msg::PlannerStatus>("status", kStatusQoS);
    detections_out_ = declare_output<msg::Detections>("detections", kStatusQoS);
    // The pairing of declare_synchronized_inputs, with each IMU sample's specific
    // force replaced by the gravity filter's before it is paired.
    sync_ = std::make_shared<core::NearestStampSync<msg::PointCloud, msg::Imu>>(
        core::seconds_to_ns(params_.max_skew_s), kSecondaryQoS.depth, kCloudQoS.depth,
        [this](const core::MessagePtr<msg::PointCloud>& cloud,
               const core::MessagePtr<msg::Imu>& imu) { on_pair(*cloud, *imu); });
    declare_input<msg::PointCloud>(
        "cloud",
        [this](const core::MessagePtr<msg::PointCloud>& m) {
          sync_->add_primary(m);
          plan_if_imu_stopped(core::stamp_of(*m));
        },
        kCloudQoS);
    declare_input<msg::Imu>(
        "imu",
        [this](const core::MessagePtr<msg::Imu>& m) {
          last_imu_ = filtered(*m);
          last_imu_arrival_ns_ = clock().now();
          sync_->add_secondary(last_imu_);
        },
        kSecondaryQoS);
    declare_timer("stale_check", params_.stale_publish_period_s, [this] { check_stale(); });
  }

  void start() override {
    log().info(core::cat("planning on clouds paired with IMU samples within ",
                         params_.max_skew_s, " s; stale after ", params_.stale_input_timeout_s,
                         " s without a pair; gravity filtered with a ",
                         params_.imu_filter.time_constant_s, " s time constant"));
  }

 private:
  using SteadyClock = std::chrono::steady_clock;

  void on_pair(const msg::PointCloud& cloud, const msg::Imu& imu) {
    const auto started = SteadyClock::now();
    forget_history_if_discontinuous(core::stamp_of(cloud));
    last_pair_ns_ = clock().now();
    unmatched_at_last_pair_ = sync_->unmatched();
    frame_id_ = cloud.header().frame_id();
    msg::Header header;
    header.stamp(cloud.header().stamp());
    header.frame_id(cloud.header().frame_id());

    StageTimings timings;
    CloudView view;
    std::string cloud_problem;
    {
      ScopedStageTimer timer(timings, "convert");
      cloud_problem = adapter_.view_of(cloud, view);
    }
    const auto& a = imu.linear_acceleration();
    const Eigen::Vector3d specific_force = lidar_from_imu_ * Eigen::Vector3d(a.x(), a.y(), a.z());

    if (!cloud_problem.empty()) {
      return publish_without_path(header, msg::PLANNER_INVALID_INPUT, "cloud: " + cloud_problem,
                                  seconds_since(started), timings);
    }
    UgvPlan plan;
    try {
      plan = planner_.plan(view, specific_force);
    } catch (const std::exception& error) {
      // A planner defect, not bad input: report it, start afresh with the next frame.
      planner_.reset();
      return publish_without_path(header, msg::PLANNER_FAILED,
                                  std::string("the planner threw: ") + error.what(),
                                  seconds_since(started), timings);
    }
    timings.insert(timings.end(), plan.timings.begin(), plan.timings.end());
    msg::PlannerState state = planner_state_of(plan.status);
    if (!imu_outage_.empty()) {
      if (state == msg::PLANNER_OK) state = msg::PLANNER_DEGRADED;
      plan.reason = imu_outage_ + (plan.reason.empty() ? "" : "; " + plan.reason);
    }
    path_out_.publish(make_path(plan, header, specific_force));
    centreline_out_.publish(make_centreline(plan, header, specific_force));
    status_out_.publish(make_status(header, state, plan.reason, seconds_since(started), timings));
    detections_out_.publish(make_ugv_detections(plan, header, specific_force, params_.planner.obstacles));
    note_state(state, plan.reason);
  }

  // The IMU has stopped while clouds still come (a cable, a driver): stage 1
  // needs gravity (eq. 1-3), and for a ground vehicle the gravity filter's last
  // estimate stays good for a while, so the newest cloud is planned on with it,
  // DEGRADED and saying so, for up to imu_outage_limit_s. Stopped means both:
  // no sample has arrived for imu_timeout_s, and the cloud is stamped that long
  // after the last one (a sample still on its way, or a replay's jump in
  // stamps, is not an outage). The clouds waiting for an IMU sample are taken
  // from the pairing; older ones are not planned.
  void plan_if_imu_stopped(core::TimeNs cloud_stamp) {
    if (!last_imu_ || sync_->pending() == 0) return;
    const double silent_s = core::ns_to_seconds(clock().now() - last_imu_arrival_ns_);
    const double outage_s = core::ns_to_seconds(cloud_stamp - core::stamp_of(*last_imu_));
    if (silent_s <= params_.imu_timeout_s || outage_s <= params_.imu_timeout_s ||
        outage_s > params_.imu_outage_limit_s) {
      return;
    }
    const auto clouds = sync_->take_pending();
    imu_outage_ = core::cat("IMU: no sample for ", outage_s,
                            " s; roll and pitch from the gravity estimate before it stopped");
    on_pair(*clouds.back(), *last_imu_);
    imu_outage_.clear();
  }

  // The sample with its specific force replaced by the gravity filter's estimate
  // (gravity_filter.h): roll and pitch from a braking vehicle's accelerometer would
  // be off by a/g.
  core::MessagePtr<msg::Imu> filtered(const msg::Imu& imu) {
    const auto& f = imu.linear_acceleration();
    const auto& w = imu.angular_velocity();
    gravity_.update(core::ns_to_seconds(core::stamp_of(imu)), Eigen::Vector3d(f.x(), f.y(), f.z()),
                    Eigen::Vector3d(w.x(), w.y(), w.z()));
    auto out = std::make_shared<msg::Imu>(imu);
    const Eigen::Vector3d g = gravity_.specific_force();
    out->linear_acceleration().x(g.x());
    out->linear_acceleration().y(g.y());
    out->linear_acceleration().z(g.z());
    return out;
  }

  // The planner keeps state across frames (the step-loss stop): it forgets it when
  // the stamps go back (a replay seek, a restarted driver) or jump by more than
  // stale_input_timeout_s (the frames before are no longer the view just behind).
  void forget_history_if_discontinuous(core::TimeNs stamp) {
    if (last_cloud_stamp_ns_) {
      const core::TimeNs step = stamp - *last_cloud_stamp_ns_;
      if (step <= 0) {
        log().info(core::cat("cloud stamp went back by ", core::ns_to_seconds(-step),
                             " s: the planner forgets the frames before"));
        planner_.reset();
      } else if (step > core::seconds_to_ns(params_.stale_input_timeout_s)) {
        planner_.reset();
      }
    }
    last_cloud_stamp_ns_ = stamp;
  }

  void publish_without_path(const msg::Header& header, msg::PlannerState state,
                            const std::string& reason, double total_s,
                            const StageTimings& timings) {
    path_out_.publish(make_empty_path(header, path_status_of(state), reason));
    centreline_out_.publish(make_empty_path(header, path_status_of(state), reason));
    status_out_.publish(make_status(header, state, reason, total_s, timings));
    note_state(state, reason);
  }

  // Timer: no pair planned for stale_input_timeout_s (since the last pair, or
  // since the first check) -> stale-input status and path, each period.
  void check_stale() {
    const core::TimeNs now = clock().now();
    if (!watch_start_ns_) watch_start_ns_ = now;
    const core::TimeNs since = last_pair_ns_ ? *last_pair_ns_ : *watch_start_ns_;
    const double quiet_s = core::ns_to_seconds(now - since);
    if (quiet_s <= params_.stale_input_timeout_s) return;
    std::string reason = core::cat("no cloud paired with an IMU sample within max_skew_s = ",
                                   params_.max_skew_s, " s for ", quiet_s, " s",
                                   last_pair_ns_ ? "" : " (none since start)");
    const uint64_t unmatched = sync_->unmatched() - unmatched_at_last_pair_;
    if (unmatched > 0 || sync_->pending() > 0) {
      reason += core::cat(": ", unmatched, unmatched == 1 ? " cloud" : " clouds",
                          " without an IMU sample that close, ", sync_->pending(),
                          " waiting for one");
    } else {
      reason += ": no clouds arrived";
    }
    msg::Header header;
    header.stamp(core::to_msg_time(now));
    header.frame_id(frame_id_);
    publish_without_path(header, msg::PLANNER_STALE_INPUT, reason, 0.0, {});
  }

  // Logs when the state changes (not every frame).
  void note_state(msg::PlannerState state, const std::string& reason) {
    if (state_ && *state_ == state) return;
    const std::string text = core::cat("planner ", to_string(state), ": ", reason);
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

  FlispPlannerParams params_;
  Eigen::Matrix3d lidar_from_imu_;
  GravityFilter gravity_;
  UgvPlanner planner_;
  CloudAdapter adapter_;
  core::Output<msg::Path> path_out_;
  core::Output<msg::Path> centreline_out_;
  core::Output<msg::PlannerStatus> status_out_;
  core::Output<msg::Detections> detections_out_;
  std::shared_ptr<core::NearestStampSync<msg::PointCloud, msg::Imu>> sync_;
  core::MessagePtr<msg::Imu> last_imu_;  // filtered: specific force = gravity estimate
  core::TimeNs last_imu_arrival_ns_ = 0;  // clock time it arrived
  std::string imu_outage_;               // set while planning without the IMU
  std::optional<core::TimeNs> last_pair_ns_;
  std::optional<core::TimeNs> watch_start_ns_;
  std::optional<core::TimeNs> last_cloud_stamp_ns_;
  uint64_t unmatched_at_last_pair_ = 0;
  std::string frame_id_;
  std::optional<msg::PlannerState> state_;
};

}  // namespace flisp::ugv

FLISP_REGISTER_COMPONENT("ugv/flisp_planner", flisp::ugv::FlispPlannerComponent,
                         "FLISP UGV planner: LiDAR cloud + IMU (approximate-time pairs) -> path "
                         "along the tunnel floor, the tunnel's centreline and planner status")

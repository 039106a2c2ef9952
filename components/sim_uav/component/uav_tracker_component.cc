// sim/uav_tracker: the simulator's stand-in for the UGV's gimbal tracker. The
// UAV's ground-truth pose relative to the UGV's ground truth, in the UGV's
// body frame, as the tracker estimates it on the real team (without its
// errors). docs/components/sim_uav.md.
#include <Eigen/Geometry>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"

namespace flisp::sim {

struct UavTrackerParams {
  double rate_hz = 30.0;
  double max_stamp_gap_s = 0.02;

  void declare(core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "relative poses per second, at most one per new UGV pose [Hz]")
        .range(1.0, 1000.0);
    d.field("max_stamp_gap_s", max_stamp_gap_s,
            "largest stamp difference between the UGV and UAV poses paired [s]")
        .range(0.0, 1.0);
  }
  std::string validate() const { return ""; }
};

namespace {

Eigen::Isometry3d isometry_of(const msg::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  t.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  return t;
}

// The UAV in the UGV's body frame at the UGV pose's stamp; its twist is the
// UAV's own (its velocity in its body frame).
msg::Odometry relative_pose(const msg::Odometry& ugv, const msg::Odometry& uav) {
  const Eigen::Isometry3d ugv_from_uav = isometry_of(ugv.pose()).inverse() * isometry_of(uav.pose());
  const Eigen::Quaterniond q(ugv_from_uav.linear());
  msg::Odometry o;
  o.header().stamp(ugv.header().stamp());
  o.header().frame_id(ugv.child_frame_id());
  o.child_frame_id(uav.child_frame_id());
  o.pose().position().x(ugv_from_uav.translation().x());
  o.pose().position().y(ugv_from_uav.translation().y());
  o.pose().position().z(ugv_from_uav.translation().z());
  o.pose().orientation().x(q.x());
  o.pose().orientation().y(q.y());
  o.pose().orientation().z(q.z());
  o.pose().orientation().w(q.w());
  o.twist(uav.twist());
  return o;  // covariances stay 0: ground truth
}

}  // namespace

class SimUavTracker : public core::Component {
 public:
  static constexpr core::QoS kPoseQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                      core::WhenBusy::kKeepLatest};
  static constexpr std::size_t kHistory = 64;  // 0.64 s of 100 Hz ground truth

  explicit SimUavTracker(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<UavTrackerParams>()) {
    out_ = declare_output<msg::Odometry>("relative_pose", kPoseQoS);
    const core::QoS truth_qos{core::Reliability::kReliable, core::Durability::kVolatile,
                              static_cast<uint32_t>(kHistory), core::WhenBusy::kQueue};
    declare_input<msg::Odometry>(
        "ugv_pose", [this](const core::MessagePtr<msg::Odometry>& m) { ugv_poses_.add(m); }, truth_qos);
    declare_input<msg::Odometry>(
        "uav_pose", [this](const core::MessagePtr<msg::Odometry>& m) { uav_poses_.add(m); }, truth_qos);
    declare_timer("track", 1.0 / params_.rate_hz, [this] { track(); });
  }

 private:
  // Poses stamped before now only (core/stamped_history.h): the same pairs on
  // every lock-step run.
  void track() {
    const auto ugv = ugv_poses_.latest_before(clock().now());
    if (!ugv || ugv == last_ugv_) return;
    const core::TimeNs stamp = core::stamp_of(*ugv);
    const auto uav = uav_poses_.latest_before(stamp + 1);  // at or before the UGV's stamp
    if (!uav || core::ns_to_seconds(stamp - core::stamp_of(*uav)) > params_.max_stamp_gap_s) {
      if (!unpaired_reported_) {
        log().warn(core::cat("no UAV pose within max_stamp_gap_s (", params_.max_stamp_gap_s,
                             " s) before the UGV pose at ", core::ns_to_seconds(stamp),
                             " s: nothing published until there is"));
        unpaired_reported_ = true;
      }
      return;
    }
    unpaired_reported_ = false;
    last_ugv_ = ugv;
    out_.publish(relative_pose(*ugv, *uav));
  }

  UavTrackerParams params_;
  core::Output<msg::Odometry> out_;
  core::StampedHistory<msg::Odometry> ugv_poses_{kHistory};
  core::StampedHistory<msg::Odometry> uav_poses_{kHistory};
  core::MessagePtr<msg::Odometry> last_ugv_;
  bool unpaired_reported_ = false;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/uav_tracker", flisp::sim::SimUavTracker,
                         "stand-in for the gimbal tracker: the UAV's ground truth relative to the UGV's body")

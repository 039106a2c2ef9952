// sim/os1_lidar: the simulated Ouster OS1-64 of the tunnel simulator, a thin
// adapter around Os1Model (docs/components/sim_lidar.md). Each tick of the
// timer publishes the sweep that just ended, [now - period, now), stamped at
// its start, cast from the vehicle's latest ground-truth pose moved on with its
// twist to every column's time; optionally also as LEGACY UDP packets.
#include <cmath>
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "components/sim_lidar/component/os1_lidar_params.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_packets.h"
#include "components/sim_lidar/udp_packet_sender.h"
#include "components/sim_world/config/world_parameter.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_mesh.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::sim {
namespace {

// Older than this, a pose is held where it is: extrapolating a stale twist
// would drive the sensor through the wall.
constexpr core::TimeNs kMaxExtrapolationNs = 1'000'000'000;

std::unique_ptr<UdpPacketSender> open_sender(const Os1LidarParams& params) {
  if (!params.udp_enabled) return nullptr;
  try {
    return std::make_unique<UdpPacketSender>(params.udp_host,
                                             static_cast<uint16_t>(params.udp_lidar_port));
  } catch (const std::runtime_error& error) {
    throw core::ConfigError({}, std::string("sim/os1_lidar: parameter ") + error.what());
  }
}

Eigen::Isometry3d pose_of(const msg::Pose& pose) {
  const auto& q = pose.orientation();
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position().x(), pose.position().y(), pose.position().z());
  return result;
}

Eigen::Vector3d vector_of(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

// The odometry's pose and body twist; a stale one without its twist.
VehicleMotion motion_of(const msg::Odometry& odometry, core::TimeNs at_ns) {
  VehicleMotion motion;
  motion.pose = pose_of(odometry.pose());
  motion.stamp_ns = core::from_msg_time(odometry.header().stamp());
  if (std::llabs(at_ns - motion.stamp_ns) <= kMaxExtrapolationNs) {
    motion.linear_mps = vector_of(odometry.twist().linear());
    motion.angular_rps = vector_of(odometry.twist().angular());
  }
  return motion;
}

}  // namespace

class Os1Lidar : public core::Component {
 public:
  explicit Os1Lidar(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<Os1LidarParams>()),
        world_(load_world_parameter("sim/os1_lidar", params_.world)),
        caster_(build_world_mesh(world_), params_.threads),
        model_(params_.model_config()),
        shifts_(model_.config().beams.destagger_shifts(model_.config().columns)),
        period_ns_(std::llround(1e9 / params_.rate_hz)),
        sender_(open_sender(params_)) {
    cloud_out_ = declare_output<msg::PointCloud>("cloud");
    declare_input<msg::Odometry>("pose",
                                 [this](const core::MessagePtr<msg::Odometry>& m) { poses_.add(m); });
    declare_input<msg::Odometry>("uav_pose",
                                 [this](const core::MessagePtr<msg::Odometry>& m) { uav_poses_.add(m); });
    declare_timer("scan", 1.0 / params_.rate_hz, [this] { publish_sweep(); });
  }

 private:
  void publish_sweep() {
    // Sweeps on a grid from the first tick, as a real sensor's: stamps exactly
    // one period apart whatever the timer's jitter; a tick that lands on the
    // same grid point as the last (a late tick followed by a prompt one) is skipped.
    const core::TimeNs now = clock().now();
    if (!grid_origin_) grid_origin_ = now;
    const int64_t sweep = std::llround(static_cast<double>(now - *grid_origin_) / period_ns_);
    if (last_sweep_ && sweep <= *last_sweep_) return;
    const core::TimeNs start = *grid_origin_ + (sweep - 1) * period_ns_;
    // Poses stamped before this tick only: one stamped at the tick itself may
    // or may not have arrived yet (core/stamped_history.h), and lock-step runs
    // must repeat exactly.
    const core::MessagePtr<msg::Odometry> pose = poses_.latest_before(now);
    const core::MessagePtr<msg::Odometry> uav_pose = uav_poses_.latest_before(now);
    if (pose == nullptr) {
      if (!warned_no_pose_) log().info("no vehicle pose on 'pose' yet: no scans");
      warned_no_pose_ = true;
      return;
    }
    if (start < 0) return;  // a simulated clock's first sweep has not ended yet
    DynamicScene scene;
    scene.people = people_at(world_, core::ns_to_seconds(start));
    if (uav_pose != nullptr) {
      const Eigen::Isometry3d uav = motion_of(*uav_pose, start).at(start);
      scene.vehicles.push_back(OrientedBox{uav.translation(), uav.linear(),
                                           Eigen::Vector3d(params_.uav_half_extents_m[0],
                                                           params_.uav_half_extents_m[1],
                                                           params_.uav_half_extents_m[2])});
    }
    last_sweep_ = sweep;
    const Os1Scan scan = model_.scan(caster_, scene, motion_of(*pose, start), start, index_++);
    cloud_out_.publish(to_point_cloud(scan, shifts_, params_.frame_id));
    if (sender_) sender_->send(to_legacy_packets(scan), core::ns_to_seconds(period_ns_));
  }

  Os1LidarParams params_;
  World world_;
  RayCaster caster_;
  Os1Model model_;
  std::vector<int> shifts_;
  core::TimeNs period_ns_;
  std::unique_ptr<UdpPacketSender> sender_;
  core::Output<msg::PointCloud> cloud_out_;
  core::StampedHistory<msg::Odometry> poses_;
  core::StampedHistory<msg::Odometry> uav_poses_;
  std::optional<core::TimeNs> grid_origin_;
  std::optional<int64_t> last_sweep_;
  uint64_t index_ = 0;  // sweeps published: frame ids and the noise's stream
  bool warned_no_pose_ = false;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/os1_lidar", flisp::sim::Os1Lidar,
                         "simulated Ouster OS1-64: organized clouds cast against the world's mesh, "
                         "optionally the LEGACY UDP packet stream")

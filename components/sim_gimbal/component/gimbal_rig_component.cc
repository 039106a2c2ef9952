// sim/gimbal_rig: the UGV's pan/tilt head with its camera and Mid-70 LiDAR in
// a world file's tunnel. UGV and UAV ground truth and rate commands in; the
// head's state, the camera's image and the LiDAR's cloud out.
// docs/components/sim_gimbal.md.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/sim_gimbal/camera_renderer.h"
#include "components/sim_gimbal/gimbal_model.h"
#include "components/sim_gimbal/line_of_sight.h"
#include "components/sim_gimbal/livox_scan.h"
#include "components/aruco_markers/aruco_dictionaries.h"
#include "components/sim_gimbal/rig_geometry.h"
#include "components/sim_raycast/ray_caster.h"
#include "components/sim_world/config/world_parameter.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_mesh.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/image.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::sim {

struct GimbalRigParams {
  std::string world;
  RigGeometry rig;
  GimbalParams gimbal;
  RenderParams render;
  std::vector<double> uav_half_extents{0.25, 0.25, 0.08};
  LivoxParams livox;
  double state_rate_hz = 100.0;
  double camera_blind_after_s = -1.0;
  double camera_blind_duration_s = 0.0;
  double camera_rate_hz = 30.0;
  uint64_t seed = 1;
  std::string base_frame = "gimbal_base";
  std::string camera_frame = "camera_optical";
  std::string livox_frame = "livox";

  void declare(core::ParameterDeclaration& d) {
    d.field("world", world, "world file (docs/worlds.md)").non_empty();
    d.field("mount.x_m", rig.mount_position.x(), "gimbal_base in the UGV's base_link: x [m]")
        .range(-5.0, 5.0);
    d.field("mount.y_m", rig.mount_position.y(), "gimbal_base: y [m]").range(-5.0, 5.0);
    d.field("mount.z_m", rig.mount_position.z(), "gimbal_base: z [m]").range(-5.0, 5.0);
    d.field("mount.yaw_rad", rig.mount_yaw_rad, "gimbal_base: yaw on the vehicle [rad]")
        .range(-3.1416, 3.1416);
    d.field("camera.x_m", rig.camera_position.x(), "camera centre in gimbal_head: x [m]")
        .range(-1.0, 1.0);
    d.field("camera.y_m", rig.camera_position.y(), "camera centre: y [m]").range(-1.0, 1.0);
    d.field("camera.z_m", rig.camera_position.z(), "camera centre: z [m]").range(-1.0, 1.0);
    d.field("livox.x_m", rig.livox_position.x(), "Mid-70 origin in gimbal_head: x [m]")
        .range(-1.0, 1.0);
    d.field("livox.y_m", rig.livox_position.y(), "Mid-70 origin: y [m]").range(-1.0, 1.0);
    d.field("livox.z_m", rig.livox_position.z(), "Mid-70 origin: z [m]").range(-1.0, 1.0);

    d.field("gimbal.max_rate_radps", gimbal.max_rate_radps, "largest rate of each axis [rad/s]")
        .range(0.01, 20.0);
    d.field("gimbal.max_accel_radps2", gimbal.max_accel_radps2,
            "largest angular acceleration of each axis [rad/s^2]")
        .range(0.1, 200.0);
    d.field("gimbal.tilt_min_rad", gimbal.tilt_min_rad, "lower tilt end stop [rad]")
        .range(-1.5708, 1.5708);
    d.field("gimbal.tilt_max_rad", gimbal.tilt_max_rad, "upper tilt end stop [rad]")
        .range(-1.5708, 1.5708);
    d.field("gimbal.command_timeout_s", gimbal.command_timeout_s,
            "no command for this long: the head stops [s]")
        .range(0.01, 10.0);
    d.field("gimbal.initial_pan_rad", gimbal.initial_pan_rad, "pan at start [rad]")
        .range(-3.1416, 3.1416);
    d.field("gimbal.initial_tilt_rad", gimbal.initial_tilt_rad,
            "tilt at start, within the end stops [rad]")
        .range(-1.5708, 1.5708);

    CameraIntrinsics& c = render.camera;
    d.field("camera.width", c.width, "image width [px]").range(16, 8192);
    d.field("camera.height", c.height, "image height [px]").range(16, 8192);
    d.field("camera.fx", c.fx, "focal length x [px]").range(1.0, 1e5);
    d.field("camera.fy", c.fy, "focal length y [px]").range(1.0, 1e5);
    d.field("camera.cx", c.cx, "principal point x [px]").range(0.0, 8192.0);
    d.field("camera.cy", c.cy, "principal point y [px]").range(0.0, 8192.0);
    d.field("camera.k1", c.k1, "radial distortion k1 (OpenCV model)").range(-1.0, 1.0);
    d.field("camera.k2", c.k2, "radial distortion k2").range(-1.0, 1.0);
    d.field("camera.p1", c.p1, "tangential distortion p1").range(-0.1, 0.1);
    d.field("camera.p2", c.p2, "tangential distortion p2").range(-0.1, 0.1);
    d.field("camera.rate_hz", camera_rate_hz, "images per second [Hz]").range(1.0, 120.0);
    d.field("camera.background_level", render.background_level,
            "grey level of the unlit tunnel (0..255)")
        .range(0.0, 255.0);
    d.field("camera.body_level", render.body_level, "grey level of the UAV's body").range(0.0, 255.0);
    d.field("camera.marker_black", render.marker_black, "grey level of the marker's black cells")
        .range(0.0, 255.0);
    d.field("camera.marker_white", render.marker_white,
            "grey level of the marker's white cells and margin")
        .range(0.0, 255.0);
    d.field("camera.noise_sigma", render.noise_sigma, "std. dev. of the pixel noise [grey levels]")
        .range(0.0, 100.0);

    d.field("marker.dictionary", render.dictionary, "OpenCV ArUco dictionary")
        .one_of(flisp::aruco::aruco_dictionary_names());
    d.field("marker.id", render.marker_id, "marker id in the dictionary").range(0, 2400);
    d.field("marker.side_m", render.uav.marker.side_m, "side of the marker's black square [m]")
        .range(0.01, 2.0);
    d.field("marker.quiet_zone_cells", render.quiet_zone_cells,
            "white margin around the marker [cells]")
        .range(1, 10);
    d.field("marker.x_m", render.uav.marker.centre.x(), "marker centre in the UAV body frame: x [m]")
        .range(-2.0, 2.0);
    d.field("marker.y_m", render.uav.marker.centre.y(), "marker centre: y [m]").range(-2.0, 2.0);
    d.field("marker.z_m", render.uav.marker.centre.z(), "marker centre: z [m]").range(-2.0, 2.0);
    d.field("marker.pitch_rad", render.uav.marker.pitch_rad,
            "marker facing direction below the body's -x: 0 backwards, 1.5708 down [rad]")
        .range(0.0, 1.5708);
    d.field("uav.half_extents_m", uav_half_extents,
            "half sizes (x, y, z) of the UAV's body box, for the camera and the LiDAR [m]")
        .size(3)
        .range(0.01, 2.0);

    RosetteParams& r = livox.pattern;
    d.field("livox.field_of_view_deg", r.field_of_view_deg, "full cone angle [deg]")
        .range(1.0, 120.0);
    d.field("livox.point_rate_hz", r.point_rate_hz, "points per second [Hz]").range(1000.0, 2e6);
    d.field("livox.prism1_hz", r.prism1_hz, "first prism's turns per second [Hz]")
        .range(1.0, 10000.0);
    d.field("livox.prism2_hz", r.prism2_hz,
            "second prism's turns per second, against the first [Hz]")
        .range(1.0, 10000.0);
    d.field("livox.frame_rate_hz", livox.frame_rate_hz, "clouds per second [Hz]").range(1.0, 100.0);
    d.field("livox.min_range_m", livox.min_range_m, "nearest return [m]").range(0.0, 10.0);
    d.field("livox.max_range_m", livox.max_range_m, "farthest return [m]").range(1.0, 1000.0);
    d.field("livox.range_noise_m", livox.range_noise_m, "std. dev. of the range [m]")
        .range(0.0, 1.0);

    d.field("faults.camera_blind_after_s", camera_blind_after_s,
            "fault injection: seconds after the first image at which a light shines into "
            "the lens and every pixel saturates at 255; < 0: never [s]")
        .range(-1.0, 1e6);
    d.field("faults.camera_blind_duration_s", camera_blind_duration_s,
            "how long the camera stays blinded [s]")
        .range(0.0, 1e6);
    d.field("state_rate_hz", state_rate_hz, "gimbal steps and state messages per second [Hz]")
        .range(50.0, 1000.0);
    d.field("seed", seed, "seed of the image and range noise (same seed, same run)");
    d.field("frames.gimbal_base", base_frame, "frame of the gimbal state").non_empty();
    d.field("frames.camera", camera_frame, "camera optical frame of the images").non_empty();
    d.field("frames.livox", livox_frame, "Mid-70 frame of the clouds").non_empty();
  }

  std::string validate() const {
    if (gimbal.tilt_min_rad >= gimbal.tilt_max_rad) {
      return "gimbal.tilt_min_rad must be below gimbal.tilt_max_rad";
    }
    if (livox.min_range_m >= livox.max_range_m) {
      return "livox.min_range_m must be below livox.max_range_m";
    }
    if (render.marker_white <= render.marker_black) {
      return "camera.marker_white must be brighter than camera.marker_black";
    }
    if (render.camera.cx >= render.camera.width || render.camera.cy >= render.camera.height) {
      return "camera.cx and camera.cy must lie inside the image";
    }
    if (gimbal.initial_tilt_rad < gimbal.tilt_min_rad || gimbal.initial_tilt_rad > gimbal.tilt_max_rad) {
      return "gimbal.initial_tilt_rad must lie within the tilt end stops";
    }
    const auto& names = flisp::aruco::aruco_dictionary_names();
    if (std::find(names.begin(), names.end(), render.dictionary) == names.end()) {
      return "";  // one_of() has said so
    }
    const int markers = flisp::aruco::aruco_dictionary_size(render.dictionary);
    if (render.marker_id >= markers) {
      return "marker.id " + std::to_string(render.marker_id) + " is outside " +
             render.dictionary + " (0.." + std::to_string(markers - 1) + ")";
    }
    return "";
  }

  /// Copies the parameters shared by several models to where each reads them.
  void finish() {
    render.uav.half_extents = {uav_half_extents[0], uav_half_extents[1], uav_half_extents[2]};
    render.seed = seed;
    livox.seed = seed;
  }
};

namespace {

Eigen::Isometry3d pose_of(const msg::Odometry& o) {
  const auto& p = o.pose().position();
  const auto& q = o.pose().orientation();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.x(), p.y(), p.z()));
  t.rotate(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized());
  return t;
}

GimbalRigParams finished(GimbalRigParams p) {
  p.finish();
  return p;
}

}  // namespace

class SimGimbalRig : public core::Component {
 public:
  static constexpr core::QoS kLatestQoS{core::Reliability::kReliable,
                                        core::Durability::kVolatile, 1,
                                        core::WhenBusy::kKeepLatest};
  // Images and clouds are big and only the newest matters.
  static constexpr core::QoS kSensorQoS{core::Reliability::kBestEffort,
                                        core::Durability::kVolatile, 2,
                                        core::WhenBusy::kKeepLatest};

  explicit SimGimbalRig(core::ComponentContext& context)
      : Component(context),
        params_(finished(declare_parameters<GimbalRigParams>())),
        world_(load_world_parameter("sim/gimbal_rig", params_.world)),
        caster_(std::make_unique<RayCaster>(build_world_mesh(world_))),
        gimbal_(params_.gimbal),
        renderer_(params_.render),
        scanner_(params_.livox) {
    state_out_ = declare_output<msg::GimbalState>("state", kLatestQoS);
    image_out_ = declare_output<msg::Image>("image", kSensorQoS);
    cloud_out_ = declare_output<msg::PointCloud>("cloud", kSensorQoS);
    declare_input<msg::Odometry>(
        "ugv_pose", [this](const core::MessagePtr<msg::Odometry>& m) { ugv_poses_.add(m); });
    declare_input<msg::Odometry>(
        "uav_pose", [this](const core::MessagePtr<msg::Odometry>& m) { uav_poses_.add(m); });
    declare_input<msg::GimbalCommand>(
        "command", [this](const core::MessagePtr<msg::GimbalCommand>& m) { commands_.add(m); });
    declare_timer("gimbal", 1.0 / params_.state_rate_hz, [this] { step_gimbal(); });
    declare_timer("camera", 1.0 / params_.camera_rate_hz, [this] { publish_image(); });
    declare_timer("livox", 1.0 / params_.livox.frame_rate_hz, [this] { publish_cloud(); });
  }

 private:
  void step_gimbal() {
    const core::TimeNs now = clock().now();
    const double dt = last_step_ ? std::min(core::ns_to_seconds(now - *last_step_), 1.0)
                                 : 1.0 / params_.state_rate_hz;
    last_step_ = now;
    // Inputs stamped before this tick only: one stamped at the tick itself may
    // or may not have arrived yet (core/stamped_history.h), and lock-step runs
    // must repeat exactly. The command timeout runs from the command's stamp.
    if (const auto command = commands_.latest_before(now); command && command != applied_) {
      gimbal_.command(command->pan_rate(), command->tilt_rate(),
                      core::ns_to_seconds(core::stamp_of(*command)));
      applied_ = command;
    }
    gimbal_.step(dt, core::ns_to_seconds(now));
    msg::GimbalState s;
    s.header().stamp(core::to_msg_time(now));
    s.header().frame_id(params_.base_frame);
    s.pan(gimbal_.pan());
    s.tilt(gimbal_.tilt());
    s.pan_rate(gimbal_.pan_rate());
    s.tilt_rate(gimbal_.tilt_rate());
    state_out_.publish(std::move(s));
  }

  // The sensors need the UGV's pose; until it arrives there is nothing to see from.
  static std::optional<Eigen::Isometry3d> pose_before(
      const core::StampedHistory<msg::Odometry>& history, core::TimeNs now) {
    const core::MessagePtr<msg::Odometry> odometry = history.latest_before(now);
    if (!odometry) return std::nullopt;
    return pose_of(*odometry);
  }

  std::optional<RigPoses> poses(core::TimeNs now) {
    const std::optional<Eigen::Isometry3d> ugv = pose_before(ugv_poses_, now);
    if (!ugv) {
      if (!said_waiting_) log().info("waiting for ugv_pose before imaging and scanning");
      said_waiting_ = true;
      return std::nullopt;
    }
    return rig_poses(params_.rig, *ugv, gimbal_.pan(), gimbal_.tilt());
  }

  DynamicScene scene(double t_s, const std::optional<Eigen::Isometry3d>& uav) const {
    DynamicScene s;
    s.people = people_at(world_, t_s);
    if (uav) {
      OrientedBox box;
      box.centre = uav->translation();
      box.rotation = uav->linear();
      box.half_extents = params_.render.uav.half_extents;
      s.vehicles.push_back(box);
    }
    return s;
  }

  void publish_image() {
    const core::TimeNs now = clock().now();
    const std::optional<RigPoses> rig = poses(now);
    if (!rig) return;
    std::optional<Eigen::Isometry3d> uav = pose_before(uav_poses_, now);
    if (uav) {
      const Eigen::Vector3d marker = *uav * params_.render.uav.marker.centre;
      if (!line_of_sight(*caster_, scene(core::ns_to_seconds(now), std::nullopt),
                         rig->world_from_camera_optical.translation(), marker)) {
        uav.reset();
      }
    }
    MonoImage picture = renderer_.render(rig->world_from_camera_optical, uav, image_frames_++);
    if (!first_image_) first_image_ = now;
    if (blinded(core::ns_to_seconds(now - *first_image_))) {
      std::fill(picture.data.begin(), picture.data.end(), uint8_t{255});
    }
    msg::Image image;
    image.header().stamp(core::to_msg_time(now));
    image.header().frame_id(params_.camera_frame);
    image.height(picture.height);
    image.width(picture.width);
    image.encoding("mono8");
    image.is_bigendian(false);
    image.step(picture.width);
    image.data(picture.data);
    image_out_.publish(std::move(image));
  }

  bool blinded(double since_first_image_s) const {
    const double from = params_.camera_blind_after_s;
    return from >= 0.0 && since_first_image_s >= from &&
           since_first_image_s < from + params_.camera_blind_duration_s;
  }

  void publish_cloud() {
    const core::TimeNs now = clock().now();
    const std::optional<RigPoses> rig = poses(now);
    if (!rig) return;
    const std::vector<LivoxPoint> points =
        scanner_.scan(cloud_frames_++, rig->world_from_livox, *caster_,
                      scene(core::ns_to_seconds(now), pose_before(uav_poses_, now)));
    msg::PointCloud cloud = cloud::make_xyzi_cloud(1, static_cast<uint32_t>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const LivoxPoint& p = points[i];
      cloud::set_xyzi(cloud, 0, static_cast<uint32_t>(i), p.position.x(), p.position.y(),
                      p.position.z(), p.intensity);
    }
    cloud.is_dense(true);
    cloud.header().stamp(core::to_msg_time(now));
    cloud.header().frame_id(params_.livox_frame);
    cloud_out_.publish(std::move(cloud));
  }

  GimbalRigParams params_;
  World world_;
  std::unique_ptr<RayCaster> caster_;
  GimbalModel gimbal_;
  CameraRenderer renderer_;
  LivoxScanner scanner_;
  core::Output<msg::GimbalState> state_out_;
  core::Output<msg::Image> image_out_;
  core::Output<msg::PointCloud> cloud_out_;
  core::StampedHistory<msg::Odometry> ugv_poses_;
  core::StampedHistory<msg::Odometry> uav_poses_;
  core::StampedHistory<msg::GimbalCommand> commands_;
  core::MessagePtr<msg::GimbalCommand> applied_;
  std::optional<core::TimeNs> last_step_;
  std::optional<core::TimeNs> first_image_;
  uint64_t image_frames_ = 0;
  uint64_t cloud_frames_ = 0;
  bool said_waiting_ = false;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/gimbal_rig", flisp::sim::SimGimbalRig,
                         "simulated pan/tilt head on the UGV with a camera and a Mid-70 LiDAR")

// tracker/gimbal: the UGV's gimbal tracker of the UAV. Camera images, LiDAR
// clouds, the head's state, the UGV's odometry and (optionally) the UAV's own
// state from its autopilot in; the UAV's pose relative
// to the UGV (what sim/uav_tracker stands in for), the track and the head's
// rate commands out. A thin adapter around GimbalTracker
// (components/gimbal_tracker/gimbal_tracker.h); docs/components/gimbal_tracker.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/aruco_markers/aruco_dictionaries.h"
#include "components/gimbal_tracker/gimbal_tracker.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/image.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/uav_bridge.h"
#include "flisp/msg/uav_track.h"

namespace flisp::tracker {

struct GimbalTrackerComponentParams {
  GimbalTrackerParams tracker;
  double rate_hz = 50.0;
  double max_measurement_age_s = 0.5;
  bool use_uav_state = false;
  double uav_state_timeout_s = 0.5;
  std::string base_frame = "base_link";
  std::string uav_frame = "uav/base_link";

  void declare(core::ParameterDeclaration& d) {
    GimbalTrackerParams& t = tracker;
    d.field("rate_hz", rate_hz, "track, pose and gimbal command outputs per second [Hz]")
        .range(5.0, 1000.0);
    d.field("max_measurement_age_s", max_measurement_age_s,
            "images and clouds older than this at a tick are dropped [s]")
        .range(0.01, 5.0);
    d.field("use_uav_state", use_uav_state,
            "declare the uav_state input (the UAV's own state from its autopilot, e.g. the "
            "MAVLink bridge's vehicle_state) and predict the UAV's yaw with its yaw rate; false: "
            "the UAV is assumed to hold its heading between marker fixes");
    d.field("uav_state_timeout_s", uav_state_timeout_s,
            "uav_state's yaw rate is used while its newest sample is younger than this (else the "
            "UAV is assumed to hold its heading) [s]")
        .range(0.01, 5.0);
    d.field("frames.base", base_frame, "the UGV's body frame (header of the outputs)").non_empty();
    d.field("frames.uav", uav_frame, "the UAV's body frame (child of relative_pose)").non_empty();

    d.field("mount.x_m", t.rig.mount_position.x(), "gimbal_base in the UGV's base_link: x [m]")
        .range(-5.0, 5.0);
    d.field("mount.y_m", t.rig.mount_position.y(), "gimbal_base: y [m]").range(-5.0, 5.0);
    d.field("mount.z_m", t.rig.mount_position.z(), "gimbal_base: z [m]").range(-5.0, 5.0);
    d.field("mount.yaw_rad", t.rig.mount_yaw_rad, "gimbal_base: yaw on the vehicle [rad]")
        .range(-3.1416, 3.1416);
    d.field("camera.x_m", t.rig.camera_position.x(), "camera centre in gimbal_head: x [m]")
        .range(-1.0, 1.0);
    d.field("camera.y_m", t.rig.camera_position.y(), "camera centre: y [m]").range(-1.0, 1.0);
    d.field("camera.z_m", t.rig.camera_position.z(), "camera centre: z [m]").range(-1.0, 1.0);
    d.field("livox.x_m", t.rig.livox_position.x(), "LiDAR origin in gimbal_head: x [m]")
        .range(-1.0, 1.0);
    d.field("livox.y_m", t.rig.livox_position.y(), "LiDAR origin: y [m]").range(-1.0, 1.0);
    d.field("livox.z_m", t.rig.livox_position.z(), "LiDAR origin: z [m]").range(-1.0, 1.0);

    CameraIntrinsics& c = t.camera;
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

    d.field("marker.dictionary", t.marker.dictionary, "OpenCV ArUco dictionary of the UAV's marker")
        .one_of(flisp::aruco::aruco_dictionary_names());
    d.field("marker.id", t.marker.marker_id, "the UAV's marker id in the dictionary").range(0, 2400);
    d.field("marker.side_m", t.marker.side_m, "side of the marker's black square [m]").range(0.01, 2.0);
    d.field("marker.quiet_zone_cells", t.marker.quiet_zone_cells,
            "white margin around the marker [cells]")
        .range(1, 10);
    d.field("marker.x_m", t.placement.centre.x(), "marker centre in the UAV body frame: x [m]")
        .range(-2.0, 2.0);
    d.field("marker.y_m", t.placement.centre.y(), "marker centre: y [m]").range(-2.0, 2.0);
    d.field("marker.z_m", t.placement.centre.z(), "marker centre: z [m]").range(-2.0, 2.0);
    d.field("marker.pitch_rad", t.placement.pitch_rad,
            "marker facing direction below the body's -x: 0 backwards, 1.5708 down [rad]")
        .range(0.0, 1.5708);
    d.field("marker.pixel_sigma", t.marker_pixel_sigma, "std. dev. of the marker centre [px]")
        .range(0.01, 20.0);
    d.field("marker.range_sigma_px", t.marker_range_sigma_px,
            "std. dev. of the marker's side, for its PnP range [px]")
        .range(0.01, 20.0);
    d.field("marker.yaw_sigma_rad", t.marker_yaw_sigma_rad, "std. dev. of the marker's yaw [rad]")
        .range(0.001, 3.0);

    d.field("blob.threshold", t.blob.threshold, "grey level above which a pixel is bright")
        .range(1.0, 254.0);
    d.field("blob.min_area_px", t.blob.min_area_px, "smallest bright blob [px]").range(1.0, 1e6);
    d.field("blob.max_area_px", t.blob.max_area_px, "largest bright blob [px]").range(1.0, 1e7);
    d.field("blob.pixel_sigma", t.blob_pixel_sigma, "std. dev. of a blob's centroid [px]")
        .range(0.01, 50.0);

    d.field("lidar.cluster_tolerance_m", t.lidar.cluster_tolerance_m,
            "largest gap between points of one cluster [m]")
        .range(0.01, 2.0);
    d.field("lidar.min_points", t.lidar.min_points, "fewest points of a UAV cluster").range(1, 10000);
    d.field("lidar.max_extent_m", t.lidar.max_extent_m, "largest UAV cluster radius [m]")
        .range(0.05, 10.0);
    d.field("lidar.centre_depth_m", t.lidar.centre_depth_m,
            "body centre behind the visible points' centroid, along the line of sight [m]")
        .range(0.0, 2.0);
    d.field("lidar.sigma_m", t.lidar_sigma_m, "std. dev. of a LiDAR fix, each axis [m]")
        .range(0.001, 5.0);
    d.field("lidar.ray_radius_m", t.lidar_ray_radius_m,
            "acquisition: radius around a blob's bearing [m]")
        .range(0.05, 5.0);
    d.field("lidar.max_search_radius_m", t.lidar_max_search_radius_m,
            "largest search sphere around the prediction [m]")
        .range(0.1, 10.0);
    d.field("lidar.isolation_m", t.lidar.isolation_m,
            "free space a UAV cluster needs around it [m]")
        .range(0.0, 5.0);
    d.field("lidar.max_neighbours", t.lidar.max_neighbours,
            "points allowed in that free space").range(0, 1000);
    d.field("lidar.min_range_m", t.lidar_min_range_m, "acquisition: nearest UAV [m]").range(0.0, 100.0);
    d.field("lidar.max_range_m", t.lidar_max_range_m, "acquisition: farthest UAV [m]").range(0.1, 500.0);

    d.field("filter.accel_noise", t.kalman.accel_noise,
            "UAV acceleration spectral density [m^2/s^3]")
        .range(1e-4, 1e3);
    d.field("filter.initial_speed_sigma", t.kalman.initial_speed_sigma,
            "velocity std. dev. of a new track [m/s]")
        .range(0.01, 100.0);
    d.field("filter.gate_bearing", t.kalman.gate_bearing, "chi-square gate of bearings (2 dof)")
        .range(1.0, 1e4);
    d.field("filter.gate_position", t.kalman.gate_position, "chi-square gate of positions (3 dof)")
        .range(1.0, 1e4);
    d.field("filter.yaw_noise", t.yaw.yaw_rate_noise, "yaw random-walk density [rad^2/s]")
        .range(1e-6, 10.0);
    d.field("filter.search_gate_sigmas", t.gate_sigmas,
            "search windows around the prediction [std. devs.]")
        .range(0.5, 20.0);

    d.field("track.coast_after_s", t.track.coast_after_s, "no fix for this long: coasting [s]")
        .range(0.01, 10.0);
    d.field("track.max_coast_s", t.track.max_coast_s, "coasting longer than this: lost [s]")
        .range(0.05, 60.0);
    d.field("track.max_position_sigma_m", t.track.max_position_sigma_m,
            "prediction std. dev. beyond which the track is lost [m]")
        .range(0.01, 100.0);
    d.field("track.confirm_fixes", t.track.confirm_fixes,
            "fixes in a row that start (or restart) a track")
        .range(1, 100);
    d.field("track.confirm_window_s", t.track.confirm_window_s,
            "largest gap between confirming fixes [s]")
        .range(0.01, 10.0);

    declare_pid(d, "pan", t.pan_pid);
    declare_pid(d, "tilt", t.tilt_pid);
    d.field("search.pan_rad", t.search.pan_rad, "search centre before any track: pan [rad]")
        .range(-3.1416, 3.1416);
    d.field("search.tilt_rad", t.search.tilt_rad, "search tilt before any track [rad]")
        .range(-1.5708, 1.5708);
    d.field("search.amplitude_rad", t.search.amplitude_rad, "pan sweep either side [rad]")
        .range(0.0, 3.1416);
    d.field("search.rate_radps", t.search.rate_radps, "pan sweep speed [rad/s]").range(0.0, 10.0);
  }

  static void declare_pid(core::ParameterDeclaration& d, const std::string& axis, AxisPidParams& p) {
    d.field(axis + ".kp", p.kp, axis + " PID proportional gain [1/s]").range(0.0, 100.0);
    d.field(axis + ".ki", p.ki, axis + " PID integral gain [1/s^2]").range(0.0, 100.0);
    d.field(axis + ".kd", p.kd, axis + " PID derivative gain").range(0.0, 10.0);
    d.field(axis + ".max_rate_radps", p.max_rate, axis + " rate command saturation [rad/s]")
        .range(0.01, 20.0);
    d.field(axis + ".max_integral", p.max_integral, axis + " integral bound [rad s]")
        .range(0.0, 10.0);
    d.field(axis + ".deadband_rad", p.deadband, axis + " pointing error deadband [rad]")
        .range(0.0, 0.5);
  }

  std::string validate() const {
    const GimbalTrackerParams& t = tracker;
    if (t.camera.cx >= t.camera.width || t.camera.cy >= t.camera.height) {
      return "camera.cx and camera.cy must lie inside the image";
    }
    if (t.blob.min_area_px >= t.blob.max_area_px) {
      return "blob.min_area_px must be below blob.max_area_px";
    }
    if (t.lidar_min_range_m >= t.lidar_max_range_m) {
      return "lidar.min_range_m must be below lidar.max_range_m";
    }
    if (t.track.coast_after_s >= t.track.max_coast_s) {
      return "track.coast_after_s must be below track.max_coast_s";
    }
    const auto& names = flisp::aruco::aruco_dictionary_names();
    if (std::find(names.begin(), names.end(), t.marker.dictionary) == names.end()) {
      return "";  // one_of() has said so
    }
    const int markers = flisp::aruco::aruco_dictionary_size(t.marker.dictionary);
    if (t.marker.marker_id >= markers) {
      return "marker.id " + std::to_string(t.marker.marker_id) + " is outside " +
             t.marker.dictionary + " (0.." + std::to_string(markers - 1) + ")";
    }
    return "";
  }
};

namespace {

msg::TrackState to_msg(TrackState s) {
  switch (s) {
    case TrackState::kSearching: return msg::TrackState::TRACK_SEARCHING;
    case TrackState::kTracking: return msg::TrackState::TRACK_TRACKING;
    case TrackState::kCoasting: return msg::TrackState::TRACK_COASTING;
    case TrackState::kLost: return msg::TrackState::TRACK_LOST;
  }
  return msg::TrackState::TRACK_LOST;
}

msg::Vector3 to_msg(const Eigen::Vector3d& v) {
  msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

// The head's angles at `stamp`: the newest state at or before it, moved on
// at its rates (states come at 100 Hz; at 1 rad/s 10 ms is 1 cm at 1 m).
std::optional<PointingAngles> head_at(const core::StampedHistory<msg::GimbalState>& states,
                                      core::TimeNs stamp) {
  const auto s = states.latest_before(stamp + 1);
  if (!s) return std::nullopt;
  const double dt = core::ns_to_seconds(stamp - core::stamp_of(*s));
  return PointingAngles{s->pan() + s->pan_rate() * dt, s->tilt() + s->tilt_rate() * dt};
}

}  // namespace

class GimbalTrackerComponent : public core::Component {
 public:
  static constexpr core::QoS kOutputQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                        core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kSensorQoS{core::Reliability::kBestEffort, core::Durability::kVolatile,
                                        4, core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kStateQoS{core::Reliability::kReliable, core::Durability::kVolatile, 64,
                                       core::WhenBusy::kQueue};
  static constexpr std::size_t kMaxPending = 32;

  explicit GimbalTrackerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<GimbalTrackerComponentParams>()),
        tracker_(params_.tracker) {
    pose_out_ = declare_output<msg::Odometry>("relative_pose", kOutputQoS);
    track_out_ = declare_output<msg::UavTrack>("track", kOutputQoS);
    command_out_ = declare_output<msg::GimbalCommand>("gimbal_command", kOutputQoS);
    declare_input<msg::Image>(
        "image", [this](const core::MessagePtr<msg::Image>& m) { queue({core::stamp_of(*m), m, {}}); },
        kSensorQoS);
    declare_input<msg::PointCloud>(
        "cloud",
        [this](const core::MessagePtr<msg::PointCloud>& m) { queue({core::stamp_of(*m), {}, m}); },
        kSensorQoS);
    declare_input<msg::GimbalState>(
        "gimbal_state", [this](const core::MessagePtr<msg::GimbalState>& m) { states_.add(m); },
        kStateQoS);
    declare_input<msg::Odometry>(
        "ugv_odometry", [this](const core::MessagePtr<msg::Odometry>& m) { odometry_.add(m); },
        kStateQoS);
    if (params_.use_uav_state) {
      declare_input<msg::VehicleState>(
          "uav_state", [this](const core::MessagePtr<msg::VehicleState>& m) { uav_states_.add(m); },
          kStateQoS);
    }
    declare_timer("tick", 1.0 / params_.rate_hz, [this] { tick(); });
  }

 private:
  struct Pending {
    core::TimeNs stamp;
    core::MessagePtr<msg::Image> image;
    core::MessagePtr<msg::PointCloud> cloud;
  };

  void queue(Pending p) {
    pending_.push_back(std::move(p));
    if (pending_.size() > kMaxPending) {
      std::sort(pending_.begin(), pending_.end(),
                [](const Pending& a, const Pending& b) { return a.stamp < b.stamp; });
      pending_.erase(pending_.begin());
      warn_once("pending", "more than " + std::to_string(kMaxPending) +
                               " images and clouds waiting: dropping the oldest (tracker too slow?)");
    }
  }

  void warn_once(const std::string& key, const std::string& text) {
    if (warned_.insert(key).second) log().warn(text);
  }

  // Sensor data stamped before this tick, in stamp order (lock-step runs see
  // the same inputs in the same order: core/stamped_history.h), then the outputs.
  void tick() {
    const core::TimeNs now = clock().now();
    std::stable_sort(pending_.begin(), pending_.end(),
                     [](const Pending& a, const Pending& b) { return a.stamp < b.stamp; });
    std::size_t used = 0;
    for (; used < pending_.size() && pending_[used].stamp < now; ++used) process(pending_[used], now);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
    if (tracker_.dropped() > 0) {
      warn_once("late", "images or clouds arrived after newer ones were processed: dropped (" +
                            std::to_string(tracker_.dropped()) + " so far)");
    }
    publish(now);
  }

  void process(const Pending& p, core::TimeNs now) {
    if (core::ns_to_seconds(now - p.stamp) > params_.max_measurement_age_s) {
      warn_once("old", "dropping images or clouds older than max_measurement_age_s");
      return;
    }
    const std::optional<PointingAngles> head = head_at(states_, p.stamp);
    if (!head) {
      warn_once("no_state", "no gimbal_state before a sensor message yet: it is skipped");
      return;
    }
    if (const auto odometry = odometry_.latest_before(p.stamp + 1)) {
      tracker_.set_ugv_yaw_rate(odometry->twist().angular().z());
    }
    tracker_.set_uav_yaw_rate(uav_yaw_rate(p.stamp));
    const double t = core::ns_to_seconds(p.stamp);
    if (p.image) {
      const msg::Image& image = *p.image;
      const std::string problem = check_mono8(image.encoding(), image.width(), image.height(),
                                              image.step(), image.data().size());
      if (!problem.empty()) {
        warn_once("image:" + problem, "image seq " + std::to_string(image.header().seq()) +
                                          " skipped: " + problem);
        return;
      }
      if (image.width() != params_.tracker.camera.width ||
          image.height() != params_.tracker.camera.height) {
        warn_once("image_size", "image " + std::to_string(image.width()) + "x" +
                                    std::to_string(image.height()) +
                                    " does not match camera.width x camera.height: skipped");
        return;
      }
      tracker_.add_image(t, {image.width(), image.height(), image.step(), image.data().data()},
                         head->pan_rad, head->tilt_rad);
    } else {
      const msg::PointCloud& cloud = *p.cloud;
      std::string problem = cloud::check_geometry(cloud);
      points_.clear();
      if (problem.empty()) {
        try {
          cloud::for_each_xyz(cloud, [this](double x, double y, double z) {
            points_.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
          });
        } catch (const std::invalid_argument& e) {
          problem = e.what();
        }
      }
      if (!problem.empty()) {
        warn_once("cloud:" + problem, "cloud seq " + std::to_string(cloud.header().seq()) +
                                          " skipped: " + problem);
        return;
      }
      tracker_.add_scan(t, points_, head->pan_rad, head->tilt_rad);
    }
  }

  void publish(core::TimeNs now) {
    const double t = core::ns_to_seconds(now);
    if (const auto odometry = odometry_.latest_before(now)) {
      tracker_.set_ugv_yaw_rate(odometry->twist().angular().z());
    }
    tracker_.set_uav_yaw_rate(uav_yaw_rate(now));
    const TrackEstimate e = tracker_.update(t);
    report(e);
    msg::UavTrack track;
    track.header().stamp(core::to_msg_time(now));
    track.header().frame_id(params_.base_frame);
    track.state(to_msg(e.state));
    track.time_since_measurement(std::isfinite(e.time_since_fix_s) ? e.time_since_fix_s : -1.0);
    if (e.has_estimate) {
      track.position(to_msg(e.position));
      track.velocity(to_msg(e.velocity));
      for (int i = 0; i < 9; ++i) track.position_covariance()[i] = e.position_covariance(i / 3, i % 3);
      pose_out_.publish(relative_pose(e, now));
    }
    track_out_.publish(std::move(track));

    const std::optional<PointingAngles> head = head_at(states_, now - 1);
    if (!head) return;
    const double dt = last_command_ ? core::ns_to_seconds(now - *last_command_) : 1.0 / params_.rate_hz;
    last_command_ = now;
    const GimbalRates rates = tracker_.gimbal_command(t, head->pan_rad, head->tilt_rad, dt);
    msg::GimbalCommand command;
    command.header().stamp(core::to_msg_time(now));
    command.header().frame_id(params_.base_frame);
    command.pan_rate(rates.pan_rate);
    command.tilt_rate(rates.tilt_rate);
    command_out_.publish(std::move(command));
  }

  // The UAV's own yaw rate at `stamp` (its body z rate: it flies level), 0
  // without a recent uav_state with an attitude.
  double uav_yaw_rate(core::TimeNs stamp) {
    const auto s = uav_states_.latest_before(stamp + 1);
    if (!s || !s->attitude_valid() ||
        core::ns_to_seconds(stamp - core::stamp_of(*s)) > params_.uav_state_timeout_s) {
      return 0.0;
    }
    return s->angular_velocity().z();
  }

  // As sim/uav_tracker's: the UAV in the UGV's base_link, its twist the UAV's
  // own velocity in its body frame (the relative velocity plus the UGV's).
  msg::Odometry relative_pose(const TrackEstimate& e, core::TimeNs now) const {
    msg::Odometry o;
    o.header().stamp(core::to_msg_time(now));
    o.header().frame_id(params_.base_frame);
    o.child_frame_id(params_.uav_frame);
    o.pose().position(to_msg(e.position));
    const Eigen::Quaterniond q(Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitZ()));
    o.pose().orientation().x(q.x());
    o.pose().orientation().y(q.y());
    o.pose().orientation().z(q.z());
    o.pose().orientation().w(q.w());
    // (x, y, z, roll, pitch, yaw): roll and pitch are not observed (variance
    // pi^2, the covariance of an unknown angle).
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) o.pose_covariance()[i * 6 + j] = e.position_covariance(i, j);
    }
    o.pose_covariance()[3 * 6 + 3] = M_PI * M_PI;
    o.pose_covariance()[4 * 6 + 4] = M_PI * M_PI;
    o.pose_covariance()[5 * 6 + 5] = e.yaw_variance;
    Eigen::Vector3d ugv_velocity = Eigen::Vector3d::Zero();
    if (const auto odometry = odometry_.latest_before(now)) {
      const auto& v = odometry->twist().linear();
      ugv_velocity = {v.x(), v.y(), v.z()};
    }
    const Eigen::Matrix3d body_from_base =
        Eigen::AngleAxisd(-e.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    o.twist().linear(to_msg(body_from_base * (e.velocity + ugv_velocity)));
    const Eigen::Matrix3d v_cov = body_from_base * e.velocity_covariance * body_from_base.transpose();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) o.twist_covariance()[i * 6 + j] = v_cov(i, j);
    }
    return o;
  }

  void report(const TrackEstimate& e) {
    if (e.state == last_state_) return;
    last_state_ = e.state;
    const std::string text = std::string("track ") + to_string(e.state) +
                             (e.reason.empty() ? "" : ": " + e.reason);
    if (e.state == TrackState::kTracking) {
      log().info(text);
    } else {
      log().warn(text);
    }
  }

  GimbalTrackerComponentParams params_;
  GimbalTracker tracker_;
  core::Output<msg::Odometry> pose_out_;
  core::Output<msg::UavTrack> track_out_;
  core::Output<msg::GimbalCommand> command_out_;
  core::StampedHistory<msg::GimbalState> states_{64};
  core::StampedHistory<msg::Odometry> odometry_{64};
  core::StampedHistory<msg::VehicleState> uav_states_{64};
  std::vector<Pending> pending_;
  std::vector<Eigen::Vector3f> points_;
  std::optional<core::TimeNs> last_command_;
  TrackState last_state_ = TrackState::kSearching;
  std::set<std::string> warned_;
};

}  // namespace flisp::tracker

FLISP_REGISTER_COMPONENT("tracker/gimbal", flisp::tracker::GimbalTrackerComponent,
                         "the UGV's gimbal tracker of the UAV: camera and LiDAR to its relative pose")

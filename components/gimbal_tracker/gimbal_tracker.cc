#include "components/gimbal_tracker/gimbal_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace flisp::tracker {
namespace {

// A blob's bearing may start a track with the LiDAR only this soon after it.
constexpr double kRayLifetimeS = 0.3;
// The marker plate's side over the black square's (2-cell margins on a
// 6-cell marker) and how much of its face the camera sees at the usual
// angles: for the blob's expected area only.
constexpr double kPlateAreaFactor = 1.8 * 0.7;
constexpr double kMinHintRadiusPx = 12.0;
// A marker pose whose body is tilted more than this is not the level UAV's:
// its yaw is not used.
constexpr double kMaxMarkerTiltRad = 0.35;
// How far a leading UAV's heading is from its bearing before the marker has
// measured it [rad^2].
constexpr double kUnknownYawVariance = 0.25;

}  // namespace

const char* to_string(Measurement m) {
  switch (m) {
    case Measurement::kNone: return "none";
    case Measurement::kMarker: return "marker";
    case Measurement::kBlob: return "blob";
    case Measurement::kLidar: return "lidar";
    case Measurement::kGatedOut: return "gated out";
    case Measurement::kDropped: return "dropped";
  }
  return "?";
}

GimbalTracker::GimbalTracker(const GimbalTrackerParams& params)
    : params_(params),
      marker_detector_(std::make_unique<MarkerDetector>(params.marker, params.camera)),
      filter_(params.kalman),
      yaw_(params.yaw),
      state_(params.track),
      pid_(params.pan_pid, params.tilt_pid),
      search_centre_{params.search.pan_rad, params.search.tilt_rad} {}

GimbalTracker::~GimbalTracker() = default;

void GimbalTracker::advance_to(double t_s) {
  if (filter_time_s_) {
    const double dt = t_s - *filter_time_s_;
    filter_.predict(dt, ugv_yaw_rate_);
    yaw_.predict(dt, uav_yaw_rate_ - ugv_yaw_rate_);
  }
  filter_time_s_ = std::max(t_s, filter_time_s_.value_or(t_s));
}

void GimbalTracker::fix(double t_s, bool from_camera) {
  state_.fix(t_s, from_camera);
  search_start_s_.reset();
}

double GimbalTracker::offset_yaw(const Eigen::Vector3d& p) const {
  // Before the marker has given a yaw, assume the UAV leads: its rear (and the
  // plate) faces the UGV.
  return yaw_.known() ? yaw_.yaw() : std::atan2(p.y(), p.x());
}

Eigen::Vector3d GimbalTracker::marker_offset(const Eigen::Vector3d& p) const {
  return Eigen::AngleAxisd(offset_yaw(p), Eigen::Vector3d::UnitZ()) * params_.placement.centre;
}

Eigen::Matrix3d GimbalTracker::marker_offset_covariance(const Eigen::Vector3d& p) const {
  // The offset turns with the yaw: its derivative times the yaw's variance.
  const Eigen::Vector3d m = marker_offset(p);
  const Eigen::Vector3d derivative(-m.y(), m.x(), 0.0);
  const double variance = yaw_.known() ? std::min(yaw_.variance(), 1.0) : kUnknownYawVariance;
  return derivative * derivative.transpose() * variance;
}

double GimbalTracker::lateral_sigma() const {
  if (!filter_.initialised()) return std::numeric_limits<double>::infinity();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(filter_.position_covariance());
  return std::sqrt(std::max(eigen.eigenvalues().maxCoeff(), 0.0));
}

Measurement GimbalTracker::use_marker(double t_s, const MarkerObservation& o,
                                      const Eigen::Isometry3d& base_from_camera) {
  const Eigen::Isometry3d marker_from_body = body_from_marker(params_.placement).inverse();
  // The planar pose's two solutions (a small marker's tilt is ambiguous): the
  // UAV flies level, so the true one has the body's z axis nearest to the
  // UGV's (which drives on a near-level floor).
  std::size_t choice = 0;
  double tilt = M_PI;
  for (std::size_t i = 0; i < o.camera_from_marker.size(); ++i) {
    const Eigen::Isometry3d body = base_from_camera * o.camera_from_marker[i] * marker_from_body;
    const double off_level = std::acos(std::clamp(body.linear()(2, 2), -1.0, 1.0));
    if (off_level < tilt) {
      tilt = off_level;
      choice = i;
    }
  }
  const Eigen::Isometry3d base_from_body =
      base_from_camera * o.camera_from_marker[choice] * marker_from_body;
  // Position: along the marker centre's ray (precise) at PnP's range (poor
  // for a small marker: a side error of a pixel in `side_px`), plus the
  // plate's offset on the body turned by the yaw (the level UAV's).
  const Eigen::Vector3d camera = base_from_camera.translation();
  const double range =
      ((base_from_camera * o.camera_from_marker[choice]).translation() - camera).norm();
  const Eigen::Vector3d ray = base_from_camera.linear() * pixel_ray(params_.camera, o.centre_px);
  const Eigen::Vector3d position = camera + ray * range - marker_offset(ray);
  const double focal = 0.5 * (params_.camera.fx + params_.camera.fy);
  const Eigen::Matrix3d covariance =
      line_of_sight_covariance(ray, range, params_.marker_pixel_sigma / focal,
                               range * params_.marker_range_sigma_px / std::max(o.side_px, 1.0)) +
      marker_offset_covariance(ray);
  if (!filter_.initialised()) {
    filter_.initialise(position, covariance);
  } else if (!filter_.update_position(position, covariance)) {
    return Measurement::kGatedOut;
  }
  // A small marker's pose turns by tenths of a radian from frame to frame:
  // its yaw counts only from `marker_min_side_for_yaw_px` on.
  if (tilt < kMaxMarkerTiltRad && o.side_px >= params_.marker_min_side_for_yaw_px) {
    yaw_.update(yaw_of(base_from_body.linear()), params_.marker_yaw_sigma_rad);
  }
  fix(t_s, true);
  return Measurement::kMarker;
}

Measurement GimbalTracker::add_image(double t_s, const MonoImageView& image, double pan_rad,
                                     double tilt_rad) {
  if (t_s < last_measurement_s_) {
    ++dropped_;
    return Measurement::kDropped;
  }
  last_measurement_s_ = t_s;
  advance_to(t_s);
  const Eigen::Isometry3d base_from_camera = params_.rig.base_from_camera(pan_rad, tilt_rad);
  const double focal = 0.5 * (params_.camera.fx + params_.camera.fy);

  std::optional<MarkerHint> marker_hint;
  std::optional<BlobHint> blob_hint;
  if (filter_.initialised()) {
    const Eigen::Vector3d marker_in_camera =
        base_from_camera.inverse() * (filter_.position() + marker_offset(filter_.position()));
    if (const auto pixel = project(params_.camera, marker_in_camera)) {
      const double side = focal * params_.marker.side_m / marker_in_camera.z();
      marker_hint = MarkerHint{*pixel, side};
      blob_hint = BlobHint{*pixel,
                           std::max(kMinHintRadiusPx, focal * params_.gate_sigmas * lateral_sigma() /
                                                          marker_in_camera.z()),
                           side * side * kPlateAreaFactor};
    }
  }
  // A confirmed track's prediction is good enough for the crop alone.
  const bool whole_image = state_.state() != TrackState::kTracking;
  if (const auto marker = marker_detector_->detect(image, marker_hint, whole_image)) {
    const Measurement m = use_marker(t_s, *marker, base_from_camera);
    if (m == Measurement::kMarker) return m;
  }
  if (filter_.initialised() && !blob_hint) return Measurement::kNone;  // predicted out of view
  const std::optional<Blob> blob = detect_bright_blob(image, params_.blob, blob_hint);
  if (!blob) return Measurement::kNone;
  const Eigen::Vector3d ray = base_from_camera.linear() * pixel_ray(params_.camera, blob->centroid_px);
  if (!filter_.initialised()) {
    acquisition_ray_ = Ray{t_s, base_from_camera.translation(), ray};
    return Measurement::kNone;
  }
  // The blob is the plate: the ray passes through the marker's centre, which
  // is off the body's by an offset known as well as the yaw is.
  const double range = (filter_.position() - base_from_camera.translation()).norm();
  const double offset_sigma =
      std::sqrt(marker_offset_covariance(filter_.position()).trace()) / std::max(range, 0.1);
  const double sigma = std::hypot(params_.blob_pixel_sigma / focal, offset_sigma);
  if (!filter_.update_bearing(base_from_camera.translation() - marker_offset(filter_.position()), ray,
                              sigma)) {
    return Measurement::kGatedOut;
  }
  fix(t_s, true);
  return Measurement::kBlob;
}

Measurement GimbalTracker::add_scan(double t_s, const std::vector<Eigen::Vector3f>& points_in_livox,
                                    double pan_rad, double tilt_rad) {
  if (t_s < last_measurement_s_) {
    ++dropped_;
    return Measurement::kDropped;
  }
  last_measurement_s_ = t_s;
  advance_to(t_s);
  const Eigen::Isometry3f base_from_livox = params_.rig.base_from_livox(pan_rad, tilt_rad).cast<float>();
  LidarScan scan;
  scan.origin = base_from_livox.translation().cast<double>();
  scan.points.reserve(points_in_livox.size());
  for (const Eigen::Vector3f& p : points_in_livox) scan.points.push_back(base_from_livox * p);

  const Eigen::Matrix3d covariance =
      Eigen::Matrix3d::Identity() * params_.lidar_sigma_m * params_.lidar_sigma_m;
  if (filter_.initialised()) {
    const double radius = std::clamp(params_.gate_sigmas * lateral_sigma() + 0.5, 0.7,
                                     params_.lidar_max_search_radius_m);
    const std::optional<LidarFix> found =
        find_uav_near(scan, params_.lidar, filter_.position(), radius);
    if (!found) return Measurement::kNone;
    if (!filter_.update_position(found->position, covariance)) return Measurement::kGatedOut;
    fix(t_s, false);
    return Measurement::kLidar;
  }
  if (!acquisition_ray_ || t_s - acquisition_ray_->t_s > kRayLifetimeS) return Measurement::kNone;
  const std::optional<LidarFix> found =
      find_uav_along(scan, params_.lidar, acquisition_ray_->origin, acquisition_ray_->direction,
                     params_.lidar_ray_radius_m, params_.lidar_min_range_m, params_.lidar_max_range_m);
  acquisition_ray_.reset();
  if (!found) return Measurement::kNone;
  filter_.initialise(found->position, covariance);
  fix(t_s, true);  // along the camera's blob: the camera's identification
  return Measurement::kLidar;
}

TrackEstimate GimbalTracker::update(double t_s) {
  TrackEstimate e;
  // The filter's estimate predicted to t_s (a copy: the filter itself stays at
  // its last measurement, so later measurements before t_s still fit in).
  UavKalmanFilter predicted = filter_;
  YawFilter yaw = yaw_;
  const double dt = filter_time_s_ ? t_s - *filter_time_s_ : 0.0;
  predicted.predict(dt, ugv_yaw_rate_);
  yaw.predict(dt, uav_yaw_rate_ - ugv_yaw_rate_);
  double sigma = std::numeric_limits<double>::infinity();
  if (predicted.initialised()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(predicted.position_covariance());
    sigma = std::sqrt(std::max(eigen.eigenvalues().maxCoeff(), 0.0));
  }
  const bool was_publishing = state_.publishing();
  state_.update(t_s, sigma);
  // The yaw filter is kept through a loss: only the marker (the UAV's own id)
  // measures it, and between fixes it goes on at the UAV's yaw rate with a
  // growing variance, so a track found again starts with the heading it had.
  if (was_publishing && state_.state() == TrackState::kLost) {
    // Search where the UAV was last believed to be.
    search_centre_ = pointing_at(params_.rig, predicted.position());
    filter_.reset();
  } else if (!state_.publishing() && filter_.initialised() &&
             state_.time_since_fix(t_s) > params_.track.confirm_window_s) {
    filter_.reset();  // a start that was not confirmed
    state_.drop();
  }
  e.state = state_.state();
  e.reason = state_.reason();
  e.time_since_fix_s = state_.time_since_fix(t_s);
  e.has_estimate = state_.publishing() && predicted.initialised();
  if (e.has_estimate) {
    e.position = predicted.position();
    e.velocity = predicted.velocity();
    e.position_covariance = predicted.position_covariance();
    e.velocity_covariance = predicted.velocity_covariance();
    e.yaw_rad = yaw.known() ? yaw.yaw() : std::atan2(e.position.y(), e.position.x());
    e.yaw_variance = yaw.variance();
  }
  return e;
}

GimbalRates GimbalTracker::gimbal_command(double t_s, double pan_rad, double tilt_rad, double dt_s) {
  PointingAngles target;
  double pan_ff = 0.0;
  double tilt_ff = 0.0;
  // Between following a track and sweeping, the integral of one is wrong for the other.
  if (filter_.initialised() != pid_following_) {
    pid_.reset();
    pid_following_ = filter_.initialised();
  }
  if (filter_.initialised()) {
    UavKalmanFilter predicted = filter_;
    predicted.predict(filter_time_s_ ? t_s - *filter_time_s_ : 0.0, ugv_yaw_rate_);
    const Eigen::Isometry3d gimbal_from_base = params_.rig.base_from_gimbal_base().inverse();
    const Eigen::Vector3d p = gimbal_from_base * predicted.position();
    const Eigen::Vector3d v = gimbal_from_base.linear() * predicted.velocity();
    target = pointing_at(params_.rig, predicted.position());
    const double rho2 = std::max(p.x() * p.x() + p.y() * p.y(), 1e-6);
    const double rho = std::sqrt(rho2);
    const double bearing_rate = (p.x() * v.y() - p.y() * v.x()) / rho2;
    const double rho_rate = (p.x() * v.x() + p.y() * v.y()) / rho;
    pan_ff = pan_feed_forward(bearing_rate, ugv_yaw_rate_);
    tilt_ff = (rho * v.z() - p.z() * rho_rate) / (rho2 + p.z() * p.z());
  } else {
    if (!search_start_s_) search_start_s_ = t_s;
    const SearchPointing s = search_pointing(params_.search, search_centre_, t_s - *search_start_s_);
    target = s.angles;
    pan_ff = s.pan_rate;  // the sweep is in the gimbal's (the UGV's) frame
  }
  return pid_.command(wrap_angle(target.pan_rad - pan_rad), target.tilt_rad - tilt_rad, pan_ff,
                      tilt_ff, dt_s);
}

}  // namespace flisp::tracker

#include "components/sim_ugv/body_plane.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>

namespace flisp::sim {

Eigen::Matrix3d body_rotation(double yaw_rad, double pitch_rad, double roll_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

BodyPlane fit_body_plane(const Terrain& terrain, const Footprint& footprint, double x_m, double y_m,
                         double yaw_rad, const BodyPlane& previous) {
  const Eigen::Matrix3d attitude = body_rotation(yaw_rad, previous.pitch_rad, previous.roll_rad);
  const Eigen::Matrix2d plan_to_heading =
      Eigen::Rotation2Dd(-yaw_rad).toRotationMatrix();  // world plan -> (forward, left)
  Eigen::Matrix<double, 4, 3> design;
  Eigen::Vector4d heights;
  double slip_sum = 0.0;
  int row = 0;
  for (const double forward : {0.5, -0.5}) {
    for (const double left : {0.5, -0.5}) {
      const Eigen::Vector3d offset =
          attitude * Eigen::Vector3d(forward * footprint.length_m, left * footprint.width_m, 0.0);
      const Eigen::Vector3d contact(x_m + offset.x(), y_m + offset.y(), previous.z_m + offset.z());
      const FloorContact floor = terrain.floor_under(contact);
      const Eigen::Vector2d uv = plan_to_heading * offset.head<2>();
      design.row(row) << 1.0, uv.x(), uv.y();
      heights(row) = floor.height_m;
      slip_sum += floor.water ? floor.wheel_slip : 0.0;
      ++row;
    }
  }
  // z = z0 + p * forward + q * left, in the heading-aligned plan frame.
  const Eigen::Vector3d plane = design.colPivHouseholderQr().solve(heights);
  const double p = plane(1);
  const double q = plane(2);
  // Body axes in the heading frame: x along the plane straight ahead, z its normal.
  const Eigen::Vector3d x_axis = Eigen::Vector3d(1.0, 0.0, p).normalized();
  const Eigen::Vector3d z_axis = Eigen::Vector3d(-p, -q, 1.0).normalized();
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);
  BodyPlane body;
  body.z_m = plane(0);
  body.pitch_rad = -std::asin(x_axis.z());
  body.roll_rad = std::atan2(y_axis.z(), z_axis.z());
  body.wheel_slip = slip_sum / 4.0;
  return body;
}

BodyPlane fit_body_plane_settled(const Terrain& terrain, const Footprint& footprint, double x_m,
                                 double y_m, double yaw_rad) {
  BodyPlane body;
  body.z_m = terrain.floor_under(Eigen::Vector3d(x_m, y_m, 0.0)).height_m;
  for (int i = 0; i < 4; ++i) body = fit_body_plane(terrain, footprint, x_m, y_m, yaw_rad, body);
  return body;
}

}  // namespace flisp::sim

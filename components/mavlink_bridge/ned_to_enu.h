// What PX4 reports, turned into this project's frames: LOCAL_POSITION_NED's
// position and velocity into ENU (x_enu = y_ned, y_enu = x_ned, z_enu = -z_ned),
// ATTITUDE's FRD-in-NED angles into the FLU body's orientation in ENU and its
// rates into FLU (p, -q, -r).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/mavlink/mavlink_messages.h"

namespace flisp::mavlink_bridge {

inline Eigen::Vector3d ned_to_enu(double north, double east, double down) { return {east, north, -down}; }

inline Eigen::Vector3d position_enu(const mavlink::LocalPositionNed& p) { return ned_to_enu(p.x, p.y, p.z); }
inline Eigen::Vector3d velocity_enu(const mavlink::LocalPositionNed& p) { return ned_to_enu(p.vx, p.vy, p.vz); }

/// The FLU body's orientation in ENU: yaw_enu = pi/2 - yaw_ned, pitch_flu = -pitch_frd, roll unchanged
/// (R = Rz(yaw) Ry(pitch) Rx(roll) in both conventions).
inline Eigen::Quaterniond orientation_enu(const mavlink::Attitude& a) {
  const double yaw = 1.5707963267948966 - a.yaw;
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-a.pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a.roll, Eigen::Vector3d::UnitX()));
}
inline Eigen::Vector3d body_rates_flu(const mavlink::Attitude& a) { return {a.rollspeed, -a.pitchspeed, -a.yawspeed}; }

}  // namespace flisp::mavlink_bridge

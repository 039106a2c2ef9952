// Where the vehicle's body sits on the floor: the plane through the floor under
// its four wheel contacts (least squares: four points, three unknowns), which
// gives the height of base_link and the body's roll and pitch. On the curved
// invert of a circular tunnel this is the chord between the wheels, so a
// vehicle off the centreline rolls by the floor's slope between its wheels.
#pragma once

#include <Eigen/Core>

#include "components/sim_ugv/terrain.h"

namespace flisp::sim {

struct Footprint {
  double length_m = 1.2;  ///< wheel base, front to rear contacts
  double width_m = 0.8;   ///< track, left to right contacts
};

struct BodyPlane {
  double z_m = 0.0;         ///< floor plane under base_link (the footprint's centre)
  double roll_rad = 0.0;    ///< R = Rz(yaw) Ry(pitch) Rx(roll), FLU body
  double pitch_rad = 0.0;   ///< nose up is negative
  double wheel_slip = 0.0;  ///< mean slip of the four wheels' floor, 0..1
};

/// Body rotation (base_link to world) from yaw, pitch and roll.
Eigen::Matrix3d body_rotation(double yaw_rad, double pitch_rad, double roll_rad);

/// The body plane at plan position (x, y) with heading yaw. The wheel contacts
/// are placed with the attitude `previous` (the last step's) so that a rolled
/// vehicle's contacts move in by cos(roll), as they do; the attitude changes
/// little per step, and fit_body_plane_settled() iterates where it may not.
BodyPlane fit_body_plane(const Terrain& terrain, const Footprint& footprint, double x_m, double y_m,
                         double yaw_rad, const BodyPlane& previous);

/// fit_body_plane() repeated until the contacts settle (a placed vehicle).
BodyPlane fit_body_plane_settled(const Terrain& terrain, const Footprint& footprint, double x_m,
                                 double y_m, double yaw_rad);

}  // namespace flisp::sim

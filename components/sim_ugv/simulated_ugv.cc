#include "components/sim_ugv/simulated_ugv.h"

namespace flisp::sim {
namespace {
// Each model draws from its own stream, so adding an error source to one does
// not change the other's numbers.
constexpr uint64_t kImuStream = 0x9E3779B97F4A7C15ull;
}  // namespace

SimulatedUgv::SimulatedUgv(const UgvModelParams& model, const ImuMount& mount, const ImuErrors& imu,
                           const WheelOdometryErrors& odometry, const Terrain& terrain, double x_m,
                           double y_m, double yaw_rad, double t_s)
    : mount_(mount),
      vehicle_(model, terrain, x_m, y_m, yaw_rad, t_s),
      imu_(mount, imu, model.seed ^ kImuStream),
      odometry_(odometry) {
  imu_.reset(t_s, vehicle_.state().position, vehicle_.state().rotation);
}

SimulatedUgv::Step SimulatedUgv::step(double dt_s) {
  Step result;
  result.collision = vehicle_.step(dt_s);
  const UgvState& state = vehicle_.state();
  result.imu = imu_.measure(state.t_s, dt_s, state.position, state.rotation, state.wheel_speed_mps);
  // The odometry's gyro is the IMU's, with its bias, noise and vibration; the
  // IMU's reading describes the previous step, so the errors are added to this
  // step's true rate, keeping the dead reckoning in step with the wheels.
  const Eigen::Vector3d gyro_error =
      mount_.rotation * (result.imu.angular_rate - imu_.truth().angular_rate);
  odometry_.update(state.wheel_speed_mps, vehicle_.motion().angular_velocity().z() + gyro_error.z(),
                   dt_s);
  return result;
}

}  // namespace flisp::sim

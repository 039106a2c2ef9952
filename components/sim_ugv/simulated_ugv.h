// One simulated vehicle: the UGV model, the LiDAR's IMU riding on it and the
// wheel odometry fed by both, advanced together one physics step at a time.
// The sim/ugv component adds timing and messages; tests drive this directly.
#pragma once

#include <cstdint>
#include <optional>

#include "components/sim_ugv/imu_model.h"
#include "components/sim_ugv/terrain.h"
#include "components/sim_ugv/ugv_model.h"
#include "components/sim_ugv/wheel_odometry.h"

namespace flisp::sim {

class SimulatedUgv {
 public:
  struct Step {
    std::optional<UgvCollision> collision;
    ImuSample imu;  ///< at the previous step (imu_model.h)
  };

  /// At rest at plan pose (x, y, yaw) at time t; the IMU draws from its own
  /// random stream derived from `model.seed`. `terrain` must outlive it.
  SimulatedUgv(const UgvModelParams& model, const ImuMount& mount, const ImuErrors& imu,
               const WheelOdometryErrors& odometry, const Terrain& terrain, double x_m, double y_m,
               double yaw_rad, double t_s);

  void command(const UgvCommand& command) { vehicle_.command(command); }
  Step step(double dt_s);

  const UgvModel& vehicle() const { return vehicle_; }
  const ImuModel& imu() const { return imu_; }
  const WheelOdometry& odometry() const { return odometry_; }

 private:
  ImuMount mount_;
  UgvModel vehicle_;
  ImuModel imu_;
  WheelOdometry odometry_;
};

}  // namespace flisp::sim

// The UAV's yaw in the UGV's base_link: measured from the marker's pose when
// the marker is read, predicted otherwise with a variance that grows with
// time. Seen from the UGV the UAV's yaw changes at the UAV's own yaw rate
// (from its autopilot) minus the UGV's; without the former the UAV is assumed
// to hold its heading, which its own follower breaks whenever it turns it.
#pragma once

#include <cmath>

namespace flisp::tracker {

struct YawFilterParams {
  double yaw_rate_noise = 0.05;  ///< random-walk spectral density [rad^2/s]
  double gate_sigmas = 4.0;      ///< measurements further from the estimate are rejected
};

class YawFilter {
 public:
  explicit YawFilter(const YawFilterParams& params) : params_(params) {}

  /// `yaw_rate`: of the UAV's yaw in base_link, the UAV's own minus the UGV's [rad/s].
  void predict(double dt_s, double yaw_rate);
  /// Returns false when gated out (the first measurement always counts).
  bool update(double yaw_rad, double sigma_rad);

  bool known() const { return known_; }
  double yaw() const { return yaw_; }              ///< (-pi, pi]; 0 until measured
  double variance() const { return variance_; }    ///< pi^2 until measured

 private:
  YawFilterParams params_;
  bool known_ = false;
  double yaw_ = 0.0;
  double variance_ = M_PI * M_PI;
};

}  // namespace flisp::tracker

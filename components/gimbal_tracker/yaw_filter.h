// The UAV's yaw in the UGV's base_link: measured from the marker's pose when
// the marker is read, held otherwise with a variance that grows with time.
// The UAV is assumed to hold its heading, so its yaw seen from the turning
// UGV changes by minus the UGV's yaw rate.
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

  void predict(double dt_s, double ugv_yaw_rate);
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

// Where the head looks while there is no track: a pan sweep (triangle wave)
// of `amplitude_rad` either side of a centre at a fixed tilt, starting at the
// centre. After a loss the centre is the track's last bearing and elevation,
// where a UAV that reappears most likely is; before any track it is the
// configured direction (ahead and up, where the UAV leads the UGV).
#pragma once

#include "components/gimbal_tracker/rig_calibration.h"

namespace flisp::tracker {

struct SearchParams {
  double pan_rad = 0.0;         ///< centre before any track (in gimbal_base)
  double tilt_rad = 0.25;
  double amplitude_rad = 0.6;   ///< either side of the centre
  double rate_radps = 0.3;      ///< sweep speed
};

/// The pointing after `t_s` of searching around `centre`, and its rates.
struct SearchPointing {
  PointingAngles angles;
  double pan_rate = 0.0;
};
SearchPointing search_pointing(const SearchParams& params, const PointingAngles& centre, double t_s);

}  // namespace flisp::tracker

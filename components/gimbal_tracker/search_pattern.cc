#include "components/gimbal_tracker/search_pattern.h"

#include <algorithm>
#include <cmath>

namespace flisp::tracker {

SearchPointing search_pointing(const SearchParams& params, const PointingAngles& centre, double t_s) {
  SearchPointing s;
  s.angles.tilt_rad = centre.tilt_rad;
  if (params.amplitude_rad <= 0.0 || params.rate_radps <= 0.0) {
    s.angles.pan_rad = centre.pan_rad;
    return s;
  }
  // One period: centre -> +A -> -A -> centre, at the sweep speed.
  const double period = 4.0 * params.amplitude_rad / params.rate_radps;
  const double phase = std::fmod(std::max(t_s, 0.0), period) / period;  // [0, 1)
  double offset;
  if (phase < 0.25) {
    offset = 4.0 * phase;
    s.pan_rate = params.rate_radps;
  } else if (phase < 0.75) {
    offset = 2.0 - 4.0 * phase;
    s.pan_rate = -params.rate_radps;
  } else {
    offset = 4.0 * phase - 4.0;
    s.pan_rate = params.rate_radps;
  }
  s.angles.pan_rad = wrap_angle(centre.pan_rad + params.amplitude_rad * offset);
  return s;
}

}  // namespace flisp::tracker

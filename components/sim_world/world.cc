#include "components/sim_world/world.h"

namespace flisp::sim {

double World::end_station_m() const {
  double length = 0.0;
  for (const Segment& segment : segments) length += segment.length_m;
  return length;
}

}  // namespace flisp::sim

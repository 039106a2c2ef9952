// What the summary says besides the record: the world, how the mission ended
// and how long it took.
#pragma once

#include <string>

#include "components/mission_monitor/mission_end.h"

namespace flisp::mission {

struct MissionFacts {
  std::string world_name;
  std::string world_file;
  double world_length_m = 0.0;
  double end_station_m = 0.0;
  int direction = 1;  ///< +1 towards the world's end, -1 towards station 0 (MissionEnd)
  MissionOutcome outcome;
  double sim_s = 0.0;   ///< simulated time from the start to the end
  double wall_s = 0.0;  ///< wall-clock time over the same span
};

/// The mission kept up with real time when simulated time advanced at least
/// this fast (sim_s / wall_s); 2 % are left for start-up and measurement.
constexpr double kKeptUpPace = 0.98;

}  // namespace flisp::mission

#include "components/sim_world/person_motion.h"

#include <cmath>

namespace flisp::sim {

Eigen::Vector2d station_lateral_at(const Person& person, double t_s) {
  const Eigen::Vector2d from(person.station_m, person.lateral_m);
  const Eigen::Vector2d to(person.to_station_m, person.to_lateral_m);
  const double length = (to - from).norm();
  if (person.speed_mps <= 0.0 || length <= 0.0) return from;
  const double round_trip = 2.0 * length;
  double walked = std::fmod(person.speed_mps * t_s, round_trip);
  if (walked < 0.0) walked += round_trip;
  const double along = walked <= length ? walked : round_trip - walked;
  return from + (to - from) * (along / length);
}

}  // namespace flisp::sim

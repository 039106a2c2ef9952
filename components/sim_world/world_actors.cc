#include "components/sim_world/world_actors.h"

#include "components/sim_world/centreline.h"
#include "components/sim_world/person_motion.h"
#include "components/sim_world/section_profile.h"

namespace flisp::sim {

std::vector<Cylinder> people_at(const World& world, double t_s) {
  const Centreline centreline(world.segments, world.slope);
  const SectionProfile profile(world.section);
  std::vector<Cylinder> cylinders;
  cylinders.reserve(world.people.size());
  for (const Person& person : world.people) {
    const Eigen::Vector2d at = station_lateral_at(person, t_s);
    // World heights are relative to the floor centreline's level, the silt's top.
    const double floor = profile.floor_height(at.y()) - profile.silt_m();
    cylinders.push_back(
        {centreline.to_world(at.x(), at.y(), floor), person.radius_m, person.height_m});
  }
  return cylinders;
}

}  // namespace flisp::sim

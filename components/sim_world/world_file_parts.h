// The world file reader's parts, one per top-level key (world_file.cc reads
// the document, the section and the centreline; world_file_objects.cc what is
// placed in the tunnel). Internal to the library.
#pragma once

#include "components/sim_world/section_profile.h"
#include "components/sim_world/world.h"
#include "components/sim_world/yaml_reader.h"

namespace flisp::sim {

/// What the objects are checked against: the tunnel read so far.
struct TunnelExtent {
  double length_m = 0.0;
  const SectionProfile* profile = nullptr;
};

std::vector<Gate> read_gates(const YamlMap& document, const TunnelExtent& tunnel);
std::vector<Person> read_people(const YamlMap& document, const TunnelExtent& tunnel);
std::vector<WaterPatch> read_water(const YamlMap& document, const TunnelExtent& tunnel);
/// `key` is "ugv_start" or "uav_start"; `fallback` is the pose when the key is absent.
StartPose read_start(const YamlMap& document, const std::string& key, bool flying,
                     const StartPose& fallback, const TunnelExtent& tunnel);

}  // namespace flisp::sim

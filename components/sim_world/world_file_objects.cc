// What the world file places in the tunnel: gates, people, water patches and
// the vehicles' start poses, each checked against the tunnel's length and section.
#include <algorithm>
#include <cmath>
#include <set>

#include "components/sim_world/world_file_parts.h"

namespace flisp::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Range stations(const TunnelExtent& tunnel) { return {0.0, tunnel.length_m, false, false, "m"}; }

Range laterals(double half_width) { return {-half_width, half_width, false, false, "m"}; }

// Names default to "<prefix><index>" and must be unique within their list.
std::string unique_name(const YamlMap& map, const std::string& prefix, std::size_t index,
                        std::set<std::string>* names) {
  const std::string name = map.text("name", prefix + std::to_string(index));
  if (name.empty()) map.fail("name", "must not be empty");
  if (!names->insert(name).second) map.fail("name", "'" + name + "' is used twice");
  return name;
}

Gate read_gate(const YamlMap& map, const TunnelExtent& tunnel) {
  const SectionProfile& profile = *tunnel.profile;
  const double r = profile.half_width_m();
  Gate gate;
  gate.thickness_m = map.number("thickness_m", gate.thickness_m, {0.0, 10.0, true, false, "m"});
  gate.station_m = map.required_number(
      "station_m", {0.0, std::max(0.0, tunnel.length_m - gate.thickness_m), false, false,
                    "m (the gate must end within the tunnel)"});
  gate.opening_width_m = map.number("opening_width_m", gate.opening_width_m,
                                    {0.0, 2.0 * r, false, true, "m (narrower than the tunnel)"});
  gate.opening_height_m =
      map.number("opening_height_m", gate.opening_height_m, {0.0, profile.height_m(), true, true, "m"});
  gate.opening_lateral_m = map.number("opening_lateral_m", 0.0, laterals(r));
  if (gate.opening_width_m == 0.0) return gate;  // closed

  const double lintel = profile.floor_height(0.0) + gate.opening_height_m;
  for (double side : {gate.opening_lateral_m - 0.5 * gate.opening_width_m,
                      gate.opening_lateral_m + 0.5 * gate.opening_width_m}) {
    if (std::abs(side) >= r) {
      map.fail("opening_lateral_m", "the opening's side at lateral " + shown(side) +
                                        " m is outside the tunnel (|lateral| < " + shown(r) + " m)");
    }
    if (profile.floor_height(side) >= lintel) {
      map.fail("opening_width_m", "the opening's side at lateral " + shown(side) +
                                      " m starts above its top (the floor rises there)");
    }
    if (profile.crown_height(side) <= lintel) {
      map.fail("opening_height_m", "the opening's top corner at lateral " + shown(side) +
                                       " m is outside the lining");
    }
  }
  return gate;
}

// A person of this radius and height fits at a lateral offset: its top corners inside the lining.
bool person_fits(const SectionProfile& profile, double lateral, double radius, double height) {
  const double top = profile.floor_height(lateral) + height;
  return std::abs(lateral) + radius < profile.half_width_m() &&
         profile.inside_lining({lateral - radius, top}) && profile.inside_lining({lateral + radius, top});
}

Person read_person(const YamlMap& map, const TunnelExtent& tunnel) {
  const SectionProfile& profile = *tunnel.profile;
  const Range across = laterals(profile.half_width_m());
  Person person;
  person.station_m = map.required_number("station_m", stations(tunnel));
  person.lateral_m = map.number("lateral_m", 0.0, across);
  person.radius_m = map.number("radius_m", person.radius_m, {0.0, 2.0, true, false, "m"});
  person.height_m = map.number("height_m", person.height_m, {0.0, 5.0, true, false, "m"});
  const auto does_not_fit = [&](double lateral) {
    return "a person " + shown(person.radius_m) + " m in radius and " + shown(person.height_m) +
           " m tall at lateral " + shown(lateral) + " m is not inside the tunnel";
  };
  if (!person_fits(profile, person.lateral_m, person.radius_m, person.height_m)) {
    map.fail_at_first({"lateral_m", "radius_m", "height_m"}, does_not_fit(person.lateral_m));
  }
  person.to_station_m = person.station_m;
  person.to_lateral_m = person.lateral_m;
  if (!map.has("walk")) return person;
  const YamlMap walk = map.map("walk", {"to_station_m", "to_lateral_m", "speed_mps"});
  person.to_station_m = walk.required_number("to_station_m", stations(tunnel));
  person.to_lateral_m = walk.number("to_lateral_m", person.lateral_m, across);
  person.speed_mps = walk.required_number("speed_mps", {0.0, 10.0, true, false, "m/s"});
  if (!person_fits(profile, person.to_lateral_m, person.radius_m, person.height_m)) {
    walk.fail_at_first({"to_lateral_m"}, does_not_fit(person.to_lateral_m));
  }
  return person;
}

WaterPatch read_patch(const YamlMap& map, const TunnelExtent& tunnel) {
  const double e = tunnel.profile->floor_half_width_m();
  WaterPatch patch;
  patch.station_start_m = map.required_number("station_start_m", {0.0, tunnel.length_m, false, true, "m"});
  patch.station_end_m = map.required_number(
      "station_end_m", {patch.station_start_m, tunnel.length_m, true, false,
                        "m (after station_start_m, within the tunnel)"});
  const Range floor{-e, e, false, false, "m (the floor's width)"};
  patch.lateral_min_m = map.number("lateral_min_m", std::max(patch.lateral_min_m, -e), floor);
  patch.lateral_max_m = map.number(
      "lateral_max_m", std::min(patch.lateral_max_m, e),
      {patch.lateral_min_m, e, true, false, "m (above lateral_min_m, within the floor)"});
  patch.wheel_slip = map.number("wheel_slip", patch.wheel_slip, {0.0, 1.0, false, false, ""});
  return patch;
}

}  // namespace

std::vector<Gate> read_gates(const YamlMap& document, const TunnelExtent& tunnel) {
  std::vector<Gate> gates;
  std::set<std::string> names;
  for (const auto& [node, place] : document.list("gates")) {
    const YamlMap map(node, node.Mark(), place,
                      {"name", "station_m", "thickness_m", "opening_width_m", "opening_height_m",
                       "opening_lateral_m"});
    Gate gate = read_gate(map, tunnel);
    gate.name = unique_name(map, "gate", gates.size(), &names);
    for (const Gate& other : gates) {
      if (gate.station_m < other.station_m + other.thickness_m &&
          other.station_m < gate.station_m + gate.thickness_m) {
        map.fail("station_m", "overlaps gate '" + other.name + "' (" + shown(other.station_m) +
                                  " to " + shown(other.station_m + other.thickness_m) + " m)");
      }
    }
    gates.push_back(gate);
  }
  return gates;
}

std::vector<Person> read_people(const YamlMap& document, const TunnelExtent& tunnel) {
  std::vector<Person> people;
  std::set<std::string> names;
  for (const auto& [node, place] : document.list("people")) {
    const YamlMap map(node, node.Mark(), place,
                      {"name", "station_m", "lateral_m", "radius_m", "height_m", "walk"});
    Person person = read_person(map, tunnel);
    person.name = unique_name(map, "person", people.size(), &names);
    people.push_back(person);
  }
  return people;
}

std::vector<WaterPatch> read_water(const YamlMap& document, const TunnelExtent& tunnel) {
  std::vector<WaterPatch> patches;
  for (const auto& [node, place] : document.list("water")) {
    const YamlMap map(node, node.Mark(), place,
                      {"station_start_m", "station_end_m", "lateral_min_m", "lateral_max_m",
                       "wheel_slip"});
    patches.push_back(read_patch(map, tunnel));
  }
  return patches;
}

StartPose read_start(const YamlMap& document, const std::string& key, bool flying,
                     const StartPose& fallback, const TunnelExtent& tunnel) {
  const SectionProfile& profile = *tunnel.profile;
  const auto inside = [&](const StartPose& pose) {
    return !flying ||
           profile.inside_lining({pose.lateral_m, profile.floor_height(pose.lateral_m) + pose.height_m});
  };
  const auto outside_message = [](const StartPose& pose) {
    return "the start " + shown(pose.height_m) + " m above the floor at lateral " +
           shown(pose.lateral_m) + " m is outside the lining";
  };
  if (!document.has(key)) {
    if (!inside(fallback)) document.fail_here(key + ": " + outside_message(fallback) + "; give " + key);
    return fallback;
  }
  std::vector<std::string> allowed{"station_m", "lateral_m", "heading_deg"};
  if (flying) allowed.push_back("height_m");
  const YamlMap map = document.map(key, allowed);
  StartPose pose;
  pose.station_m = map.number("station_m", fallback.station_m, stations(tunnel));
  // A ground vehicle starts on the floor; a flying one anywhere across the section.
  const double across = flying ? profile.half_width_m() : profile.floor_half_width_m();
  pose.lateral_m = map.number("lateral_m", fallback.lateral_m, laterals(across));
  pose.heading_rad =
      map.number("heading_deg", fallback.heading_rad * 180.0 / kPi, {-360.0, 360.0, false, false, "deg"}) *
      kPi / 180.0;
  if (!flying) return pose;
  pose.height_m = map.number("height_m", fallback.height_m, {0.0, profile.height_m(), true, true, "m"});
  if (!inside(pose)) map.fail_at_first({"height_m", "lateral_m"}, outside_message(pose));
  return pose;
}

}  // namespace flisp::sim

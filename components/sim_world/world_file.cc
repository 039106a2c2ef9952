#include "components/sim_world/world_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "components/sim_world/section_profile.h"
#include "components/sim_world/world_file_parts.h"
#include "components/sim_world/yaml_reader.h"

namespace flisp::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxLengthM = 100000.0;

CrossSection read_section(const YamlMap& document) {
  CrossSection section;
  if (!document.has("section")) return section;
  const YamlMap map = document.map("section", {"shape", "diameter_m", "silt_depth_m"});
  section.shape = map.choice("shape", {"circular", "horseshoe"}, "circular") == "circular"
                      ? CrossSection::Shape::kCircular
                      : CrossSection::Shape::kHorseshoe;
  section.diameter_m = map.number("diameter_m", section.diameter_m, {2.0, 50.0, false, false, "m"});
  // Silt up to the axis at most: above it the floor would be wider than the tunnel's middle.
  section.silt_depth_m =
      map.number("silt_depth_m", 0.0, {0.0, 0.5 * section.diameter_m, false, true, "m"});
  return section;
}

Segment read_segment(const YAML::Node& node, const YamlPlace& place, const CrossSection& section) {
  const YamlMap map(node, node.Mark(), place, {"type", "length_m", "radius_m", "angle_deg", "turn"});
  Segment segment;
  if (map.choice("type", {"straight", "arc"}, "") == "straight") {
    map.only({"type", "length_m"}, "a straight segment");
    segment.kind = Segment::Kind::kStraight;
    segment.length_m = map.required_number("length_m", {0.0, kMaxLengthM, true, false, "m"});
    return segment;
  }
  map.only({"type", "radius_m", "angle_deg", "turn"}, "an arc segment");
  segment.kind = Segment::Kind::kArc;
  // Tighter than the tunnel's diameter, the inner wall would fold over itself.
  segment.radius_m =
      map.required_number("radius_m", {section.diameter_m, kMaxLengthM, false, false, "m"});
  segment.angle_rad = map.required_number("angle_deg", {0.0, 360.0, true, false, "deg"}) * kPi / 180.0;
  segment.left = map.choice("turn", {"left", "right"}, "") == "left";
  segment.length_m = segment.radius_m * segment.angle_rad;
  return segment;
}

std::vector<Segment> read_segments(const YamlMap& document, const CrossSection& section) {
  if (!document.has("segments")) document.fail_here("missing key 'segments' (the centreline)");
  std::vector<Segment> segments;
  double length = 0.0;
  for (const auto& [node, place] : document.list("segments")) {
    segments.push_back(read_segment(node, place, section));
    length += segments.back().length_m;
    if (length > kMaxLengthM) {
      fail_at(place, node.Mark(), "makes the centreline " + std::to_string(std::lround(length)) +
                                      " m long; at most " + std::to_string(std::lround(kMaxLengthM)) +
                                      " m in all");
    }
  }
  if (segments.empty()) document.fail("segments", "needs at least one segment");
  return segments;
}

World read_world(const YAML::Node& root, const std::string& source_name) {
  const YamlMap document(root, YAML::Mark(), {source_name, ""},
                         {"name", "description", "section", "slope_percent", "segments", "gates",
                          "people", "water", "ugv_start", "uav_start"});
  World world;
  if (!document.has("name")) document.fail_here("missing key 'name'");
  world.name = document.text("name", "");
  if (world.name.empty()) document.fail("name", "must not be empty");
  world.description = document.text("description", "");
  world.section = read_section(document);
  world.slope = document.number("slope_percent", 0.0, {-20.0, 20.0, false, false, "%"}) / 100.0;
  world.segments = read_segments(document, world.section);

  const SectionProfile profile(world.section);
  const TunnelExtent tunnel{world.end_station_m(), &profile};
  world.gates = read_gates(document, tunnel);
  world.people = read_people(document, tunnel);
  world.water = read_water(document, tunnel);
  world.ugv_start = read_start(document, "ugv_start", false, StartPose{}, tunnel);
  StartPose uav_fallback = world.ugv_start;
  uav_fallback.height_m = World{}.uav_start.height_m;
  world.uav_start = read_start(document, "uav_start", true, uav_fallback, tunnel);
  return world;
}

}  // namespace

World parse_world(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail_at({source_name, ""}, e.mark, "YAML syntax error: " + e.msg);
  }
  try {
    return read_world(root, source_name);
  } catch (const YAML::Exception& e) {
    // Checks above cover the schema; this is yaml-cpp refusing something odd (an alias loop, say).
    fail_at({source_name, ""}, e.mark, "cannot read: " + e.msg);
  }
}

World load_world_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    std::error_code ignored;
    const bool relative = std::filesystem::path(path).is_relative();
    fail_at({path, ""}, YAML::Mark(),
            std::string("cannot open the world file (") + std::strerror(errno) + ")" +
                (relative ? "; relative paths start at the working directory " +
                                std::filesystem::current_path(ignored).string()
                          : ""));
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) fail_at({path, ""}, YAML::Mark(), "cannot read the world file");
  return parse_world(text.str(), path);
}

}  // namespace flisp::sim

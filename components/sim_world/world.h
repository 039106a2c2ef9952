// A simulated tunnel world, as read from a world file (docs/worlds.md): the
// tunnel's centreline and cross-section, sluice gates, people and water
// patches. Plain data; the geometry lives in centreline.h, cross_section.h,
// world_mesh.h and world_queries.h.
//
// World frame (ENU): the origin is the floor centreline at the tunnel's start
// (station 0), x points along the first segment, z up. "Station" s is the
// distance along the floor centreline in plan view [m]; "lateral" l is the
// horizontal offset from it, positive to the left [m].
#pragma once

#include <string>
#include <vector>

namespace flisp::sim {

/// One piece of the centreline in plan view: straight, or an arc turning left or right.
struct Segment {
  enum class Kind { kStraight, kArc };
  Kind kind = Kind::kStraight;
  double length_m = 0.0;  ///< straight: its length; arc: radius_m * angle_rad
  double radius_m = 0.0;  ///< arc only, of the floor centreline
  double angle_rad = 0.0; ///< arc only, > 0
  bool left = true;       ///< arc only: turns left (counter-clockwise seen from above)
};

struct CrossSection {
  enum class Shape { kCircular, kHorseshoe };
  Shape shape = Shape::kCircular;
  double diameter_m = 13.0;  ///< circular: diameter; horseshoe: span (width at springline)
  double silt_depth_m = 0.0; ///< flat floor this far above the invert; 0: none
};

/// A wall across the tunnel with a rectangular opening centred on the centreline.
struct Gate {
  std::string name;
  double station_m = 0.0;          ///< of the gate's upstream face
  double thickness_m = 0.5;
  double opening_width_m = 4.0;    ///< 0: closed
  double opening_height_m = 3.5;   ///< above the floor at the centreline
  double opening_lateral_m = 0.0;  ///< centre of the opening relative to the centreline
};

/// A person, a vertical cylinder standing on the floor. A walking person goes
/// from (station_m, lateral_m) towards (to_station_m, to_lateral_m) at speed_mps
/// and back, forever; speed 0 stands still.
struct Person {
  std::string name;
  double station_m = 0.0;
  double lateral_m = 0.0;
  double radius_m = 0.25;
  double height_m = 1.8;
  double speed_mps = 0.0;
  double to_station_m = 0.0;
  double to_lateral_m = 0.0;
};

/// A floor region (in station and lateral) that returns nothing to a LiDAR and
/// on which wheels slip.
struct WaterPatch {
  double station_start_m = 0.0;
  double station_end_m = 0.0;
  double lateral_min_m = -1.0;
  double lateral_max_m = 1.0;
  double wheel_slip = 0.3;  ///< fraction of commanded speed lost on the patch, 0..1
};

/// Where a vehicle starts: station, lateral offset, heading relative to the
/// centreline's direction there [rad] (pi: facing back towards the start).
struct StartPose {
  double station_m = 0.0;
  double lateral_m = 0.0;
  double heading_rad = 0.0;
  double height_m = 0.0;  ///< above the floor (UAV: flying height; UGV: 0)
};

struct World {
  std::string name;
  std::string description;
  CrossSection section;
  double slope = 0.0;  ///< rise of the floor centreline per metre of station (0.01 = 1 %)
  std::vector<Segment> segments;  ///< at least one
  std::vector<Gate> gates;
  std::vector<Person> people;
  std::vector<WaterPatch> water;
  StartPose ugv_start;
  StartPose uav_start{0.0, 0.0, 0.0, 3.0};
  double end_station_m() const;  ///< total length of the centreline
};

}  // namespace flisp::sim

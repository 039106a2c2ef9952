// The two vehicles of a mission, as the monitor's records are keyed.
#pragma once

namespace flisp::mission {

enum class Vehicle { kUgv, kUav };

/// "ugv" or "uav", as in topic names and the summary's keys.
inline const char* to_string(Vehicle vehicle) { return vehicle == Vehicle::kUgv ? "ugv" : "uav"; }

}  // namespace flisp::mission

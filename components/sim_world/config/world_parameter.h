// A simulator component's `world` parameter read into a World: a WorldError
// becomes a ConfigError naming the component type and the parameter, so
// `flisp check` reports a bad world file like any bad parameter. Shared by
// every sim/ component.
#pragma once

#include <string>

#include "components/sim_world/world.h"

namespace flisp::sim {

/// Throws core::ConfigError "TYPE: parameter 'world' = PATH: <what the world file says>".
World load_world_parameter(const std::string& component_type, const std::string& path);

}  // namespace flisp::sim

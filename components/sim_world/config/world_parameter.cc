#include "components/sim_world/config/world_parameter.h"

#include "components/sim_world/world_file.h"
#include "core/errors.h"

namespace flisp::sim {

World load_world_parameter(const std::string& component_type, const std::string& path) {
  try {
    return load_world_file(path);
  } catch (const WorldError& error) {
    throw core::ConfigError({}, component_type + ": parameter 'world' = " + path + ": " + error.what());
  }
}

}  // namespace flisp::sim

// Reading world files (YAML, schema in docs/worlds.md). Every problem throws a
// WorldError whose message starts "FILE:LINE:COLUMN: " at the offending key or
// value and says what is wrong and what is allowed.
#pragma once

#include <stdexcept>
#include <string>

#include "components/sim_world/world.h"

namespace flisp::sim {

class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and checks a world file.
World load_world_file(const std::string& path);
/// The same from text; `source_name` stands for the file name in messages.
World parse_world(const std::string& yaml_text, const std::string& source_name);

}  // namespace flisp::sim

// Runs the shipped closed-loop mission (config/missions/) as `flisp run` or
// `flisp launch` on one world and reads the summary its monitor writes.
#pragma once

#include <string>
#include <vector>

#include "core/json_reader.h"

namespace flisp::test {

struct MissionRun {
  int exit_status = -1;
  std::string output;       ///< everything the run printed
  std::string summary_text; ///< the monitor's JSON, as written
  core::JsonNode summary;         ///< parsed; null when the file is missing
};

/// `flisp <verb> config/missions/<mission> --world config/worlds/<world>.yaml
/// --domain <domain> --summary <temp file> <extra...>`, waited for up to 20 min.
MissionRun run_mission(const std::string& verb, const std::string& mission,
                       const std::string& world, int domain,
                       const std::vector<std::string>& extra = {});

}  // namespace flisp::test

// The mission summary for the terminal: a heading with the outcome, then one
// line per topic (distance, duration, planners, path quality, clearance,
// communication, separation, holds, collisions, cruise speed, CPU).
#pragma once

#include <string>

#include "components/mission_monitor/mission_facts.h"
#include "components/mission_monitor/mission_record.h"

namespace flisp::mission {

/// Lines ending in newlines.
std::string summary_text(const MissionRecord& record, const MissionFacts& facts);

}  // namespace flisp::mission

// The mission summary as a JSON document (docs/mission.md lists its fields).
#pragma once

#include "components/mission_monitor/json_value.h"
#include "components/mission_monitor/mission_facts.h"
#include "components/mission_monitor/mission_record.h"

namespace flisp::mission {

Json summary_json(const MissionRecord& record, const MissionFacts& facts);

}  // namespace flisp::mission

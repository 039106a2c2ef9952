// Parameters of the mission/monitor component (docs/components/mission_monitor.md).
#pragma once

#include <cstdint>
#include <string>

#include "components/mission_monitor/mission_end.h"
#include "components/mission_monitor/mission_record.h"
#include "core/parameters.h"

namespace flisp::mission {

struct MonitorParams {
  std::string world;
  std::string summary_path;  ///< "" writes no file
  uint32_t summary_listed = 10;
  EndRule end;
  RecordParams record;  ///< comm_* default to the UAV planner's reference parameters
  double display_period_s = 1.0;

  MonitorParams();
  void declare(core::ParameterDeclaration& d);
};

}  // namespace flisp::mission

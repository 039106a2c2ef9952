#include "components/mission_monitor/number_text.h"

#include <cmath>
#include <cstdio>

namespace flisp::mission {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace flisp::mission

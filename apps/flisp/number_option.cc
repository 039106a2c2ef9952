#include "apps/flisp/number_option.h"

#include <cstdlib>

namespace flisp::apps {

bool parse_number(const std::string& text, uint64_t max, uint64_t& value) {
  char* end = nullptr;
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || parsed > max) return false;
  value = parsed;
  return true;
}

}  // namespace flisp::apps

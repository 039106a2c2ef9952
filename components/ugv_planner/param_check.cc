#include "components/ugv_planner/param_check.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace flisp::ugv {

ParamCheck::ParamCheck(std::string group) : group_(std::move(group)) {}

void ParamCheck::set_group(std::string group) { group_ = std::move(group); }

void ParamCheck::range(const char* field, double value, double lo, double hi, const char* unit,
                       LowEnd low) {
  if (!ok()) return;
  const bool inside =
      std::isfinite(value) && (low == open_low ? value > lo : value >= lo) && value <= hi;
  if (inside) return;
  fail(field, number(value), (low == open_low ? "(" : "[") + number(lo) + ", " + number(hi) + "]",
       unit);
}

void ParamCheck::interval(bool inside, const char* field, double value, const std::string& text,
                          const char* unit) {
  if (!ok() || (inside && std::isfinite(value))) return;
  fail(field, number(value), text, unit);
}

void ParamCheck::count(const char* field, std::size_t value, std::size_t lo, std::size_t hi) {
  if (!ok() || (value >= lo && value <= hi)) return;
  fail(field, std::to_string(value), "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
       "");
}

void ParamCheck::require(bool condition, const std::string& message) {
  if (ok() && !condition) message_ = message;
}

std::string ParamCheck::number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void ParamCheck::fail(const char* field, const std::string& value, const std::string& bounds,
                      const char* unit) {
  message_ = group_;
  if (!message_.empty()) message_ += '.';
  message_ += field;
  message_ += " = " + value + " is outside " + bounds;
  if (*unit != '\0') message_ += std::string(" ") + unit;
}

}  // namespace flisp::ugv

// JSON text for the monitor's hand-built responses: strings and numbers as
// flisp_introspection's JSON renderer writes them (the one `flisp topic echo
// --json` and `flisp plan --json` use: RFC 8259 escapes, invalid UTF-8 bytes
// escaped, shortest round-trip numbers), so the repository keeps one JSON writer.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "core/introspection/value.h"
#include "core/introspection/value_render.h"

namespace flisp::monitor_web {

/// `text` as a JSON string literal, quotes included.
inline std::string json_quote(std::string_view text) {
  return introspection::to_json(introspection::Value::from_string(std::string(text)));
}

/// A number as JSON ("null" for NaN and infinities, which JSON lacks).
inline std::string json_number(double value) {
  return std::isfinite(value) ? introspection::to_json(introspection::Value::from_double(value)) : "null";
}

}  // namespace flisp::monitor_web

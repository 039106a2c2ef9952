// Writing JSON text by hand: strings quoted and escaped (RFC 8259).
#pragma once

#include <string>
#include <string_view>

namespace flisp::monitor_web {

/// `text` as a JSON string literal, quotes included.
std::string json_quote(std::string_view text);

/// A finite number as JSON ("null" for NaN and infinities, which JSON lacks).
std::string json_number(double value);

}  // namespace flisp::monitor_web

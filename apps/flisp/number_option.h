// Whole-number command-line values, read the same way by every subcommand.
#pragma once

#include <cstdint>
#include <string>

namespace flisp::apps {

/// `text` as a whole number 0..max into `value`; false (value untouched) for
/// anything else: empty, a sign, trailing characters, or above max.
bool parse_number(const std::string& text, uint64_t max, uint64_t& value);

}  // namespace flisp::apps

// Number and text helpers shared by to_yaml and to_json (internal).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace flisp::introspection {

/// Shortest decimal text that reads back to `value` (as a float when `single`),
/// always with a '.' before any exponent: "1.0", "0.1", "1.5e-07", "1.0e+20".
/// Precondition: `value` is finite.
std::string format_float(double value, bool single);

/// Length (1-4) of the valid UTF-8 sequence starting at text[pos], 0 when the
/// byte there does not start one (overlong forms and surrogates are invalid).
std::size_t utf8_sequence_length(std::string_view text, std::size_t pos);

/// "... (N more)", the entry standing for elements left out of an array.
std::string more_elements_text(std::size_t count);

}  // namespace flisp::introspection

// Text renderings of a decoded Value: YAML like `ros2 topic echo` for people,
// compact JSON for the browser monitor.
#pragma once

#include <cstddef>
#include <string>

#include "core/introspection/value.h"

namespace flisp::introspection {

struct RenderOptions {
  /// Elements shown per array or sequence; the rest become one "... (N more)"
  /// entry. 0 shows every element.
  std::size_t max_array_elements = 16;
  /// Byte buffers (octet/uint8 sequences and arrays) as "<1048576 bytes>";
  /// false shows them as numbers, limited like other arrays.
  bool bytes_as_summary = true;
};

/// Block YAML, one "name: value" per line, two spaces per struct level, list
/// items as "- ", ending with a newline. Strings are plain when unambiguous,
/// else double-quoted with escapes (invalid UTF-8 bytes as \xNN); the empty
/// string is ''. Floats use the shortest text that reads back to the same value
/// (float32 at float precision) and always show a '.' (1.0, 1.0e+20); NaN and
/// infinities are .nan, .inf, -.inf. Enums are "NAME  # number". Empty arrays
/// are [].
std::string to_yaml(const Value& value, const RenderOptions& options = {});

/// Compact JSON (no whitespace). Enums are their name as a string; NaN and
/// infinities are the strings "NaN", "Infinity", "-Infinity" (as in protobuf's
/// JSON mapping); integers are plain numbers even above 2^53 (JavaScript
/// readers round them); invalid UTF-8 bytes become \u00NN. Truncated arrays end
/// with the string "... (N more)".
std::string to_json(const Value& value, const RenderOptions& options = {});

}  // namespace flisp::introspection

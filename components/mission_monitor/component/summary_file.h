// Where the mission monitor writes its JSON summary: checked when it is
// configured (so a bad path fails at once, in flisp check too, not after an
// hour's mission), written whole at the end (a reader never sees half a file).
#pragma once

#include <string>

namespace flisp::mission {

/// Empty when a file can be written at `path`, else why not.
std::string unwritable_reason(const std::string& path);
/// Writes `text` to `path` through a temporary file beside it and a rename;
/// throws std::runtime_error naming the path and the system's reason.
void write_summary_file(const std::string& path, const std::string& text);

}  // namespace flisp::mission

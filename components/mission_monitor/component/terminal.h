// Whether standard output is a terminal, and how wide it is, for the progress
// line (redrawn in place on a terminal, one line per update otherwise).
#pragma once

#include <cstddef>

namespace flisp::mission {

bool stdout_is_terminal();
/// Columns of the terminal on standard output; 0 when unknown (no limit).
std::size_t stdout_columns();

}  // namespace flisp::mission

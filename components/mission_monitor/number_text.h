// Numbers as the monitor writes them for people: fixed decimals, "-" for a
// value that does not exist (NaN, infinity).
#pragma once

#include <string>

namespace flisp::mission {

/// `value` with `decimals` digits after the point; "-" when not finite.
std::string fixed(double value, int decimals);

}  // namespace flisp::mission

// What a benchmark report says about where and when it ran.
#pragma once

#include <string>

namespace flisp::bench {

/// The first line of a text file, or with `key` the value of the first line that
/// starts with it ("model name : X" gives "X"); "" when there is none.
std::string read_first_line(const std::string& path, const std::string& key = "");

/// "2026-12-13 07:30 UTC".
std::string utc_now();

/// "2 cores, <CPU model>, Linux <release>".
std::string machine_text();

}  // namespace flisp::bench

// Text helpers shared by the PCD header and ASCII data checks (internal).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flisp::pcd {

/// Splits a line at runs of space, tab and carriage return, as PCL does
/// (pcl::split with "\t\r "): no empty tokens. Stops after `max_tokens`.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens,
                  std::size_t max_tokens);

/// The token in single quotes for a message: bytes outside printable ASCII as
/// \xNN, cut to 40 characters with "...".
std::string quoted(std::string_view token);

/// A plain decimal integer (digits only) up to `max`.
bool parse_unsigned(std::string_view token, std::uint64_t max, std::uint64_t& value);

/// A number as strtod reads it (what PCL's atof fallback accepts: decimal, hex,
/// inf, nan), the whole token.
bool parse_number(std::string_view token, double& value);

/// Line [begin, end) of `text` starting at `begin`: end is the next '\n' or the
/// end of the text; returns the start of the following line.
std::size_t next_line(std::string_view text, std::size_t begin, std::string_view& line);

}  // namespace flisp::pcd

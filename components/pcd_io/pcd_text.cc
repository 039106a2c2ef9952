#include "components/pcd_io/pcd_text.h"

#include <cstdio>
#include <cstdlib>

namespace flisp::pcd {

void split_tokens(std::string_view line, std::vector<std::string_view>& tokens,
                  std::size_t max_tokens) {
  tokens.clear();
  constexpr std::string_view kDelimiters = "\t\r ";
  std::size_t start = line.find_first_not_of(kDelimiters);
  while (start != std::string_view::npos && tokens.size() < max_tokens) {
    const std::size_t end = line.find_first_of(kDelimiters, start);
    tokens.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = line.find_first_not_of(kDelimiters, end);
  }
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto byte = static_cast<unsigned char>(token[i]);
    if (byte >= 0x20 && byte < 0x7f && byte != '\'') {
      out += static_cast<char>(byte);
    } else {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      out += escape;
    }
  }
  if (token.size() > kMaxShown) out += "...";
  return out + "'";
}

bool parse_unsigned(std::string_view token, std::uint64_t max, std::uint64_t& value) {
  if (token.empty() || token.size() > 20) return false;
  std::uint64_t result = 0;
  for (const char c : token) {
    if (c < '0' || c > '9') return false;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (digit > max || result > (max - digit) / 10) return false;
    result = result * 10 + digit;
  }
  value = result;
  return true;
}

bool parse_number(std::string_view token, double& value) {
  char small[64];
  std::string large;
  const char* text = small;
  if (token.empty()) return false;
  if (token.size() < sizeof small) {
    token.copy(small, token.size());
    small[token.size()] = '\0';
  } else {
    large.assign(token);
    text = large.c_str();
  }
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end == text + token.size();
}

std::size_t next_line(std::string_view text, std::size_t begin, std::string_view& line) {
  const std::size_t end = text.find('\n', begin);
  if (end == std::string_view::npos) {
    line = text.substr(begin);
    return text.size();
  }
  line = text.substr(begin, end - begin);
  return end + 1;
}

}  // namespace flisp::pcd

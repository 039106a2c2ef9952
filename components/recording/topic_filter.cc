#include "components/recording/topic_filter.h"

#include <algorithm>

namespace flisp::recording {

bool glob_match(const std::string& pattern, const std::string& text) {
  // Iterative matching with one backtrack point: linear in practice, no recursion.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

TopicFilter::TopicFilter(bool all, std::vector<std::string> patterns, std::vector<std::string> excludes)
    : all_(all), patterns_(std::move(patterns)), excludes_(std::move(excludes)) {}

bool TopicFilter::selects(const std::string& topic) const {
  const auto matches = [&](const std::string& pattern) { return glob_match(pattern, topic); };
  if (std::any_of(excludes_.begin(), excludes_.end(), matches)) return false;
  return all_ || std::any_of(patterns_.begin(), patterns_.end(), matches);
}

}  // namespace flisp::recording

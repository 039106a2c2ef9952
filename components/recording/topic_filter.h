// Which topics `flisp record` takes: all (-a), exact names, or glob patterns
// ('*' any characters, '/' included; '?' one character), minus --exclude globs.
#pragma once

#include <string>
#include <vector>

namespace flisp::recording {

class TopicFilter {
 public:
  /// `patterns` empty with `all` false selects nothing.
  TopicFilter(bool all, std::vector<std::string> patterns, std::vector<std::string> excludes);
  bool selects(const std::string& topic) const;

 private:
  bool all_;
  std::vector<std::string> patterns_;
  std::vector<std::string> excludes_;
};

/// Glob match of the whole `text`: '*' matches any run (also across '/'), '?' one character.
bool glob_match(const std::string& pattern, const std::string& text);

}  // namespace flisp::recording

// Splits IDL text into tokens for parse_idl (internal to flisp_introspection).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flisp::introspection {

struct IdlToken {
  enum class Kind { kIdentifier, kInteger, kFloat, kString, kChar, kPunct, kEnd };

  Kind kind = Kind::kEnd;
  /// Identifier name, punctuation ("{", "::", "<<", ...), a literal as written
  /// (a string literal with its quotes), "" for kEnd.
  std::string text;
  std::uint64_t integer = 0;  ///< value of a kInteger
  int line = 1;               ///< 1-based
  int column = 1;             ///< 1-based, in bytes
};

/// The tokens of `text`, ending with one kEnd token. Skips whitespace, // and
/// /* */ comments, and lines whose first non-blank character is '#'.
/// Throws IdlError (naming `source`) on an unterminated comment or literal, an
/// integer literal above UINT64_MAX, or a character that starts no token.
std::vector<IdlToken> tokenize_idl(std::string_view text, const std::string& source);

}  // namespace flisp::introspection

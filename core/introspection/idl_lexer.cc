#include "core/introspection/idl_lexer.h"

#include <cstdio>

#include "core/introspection/idl_parser.h"

namespace flisp::introspection {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex_digit(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool is_identifier_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_identifier_char(char c) { return is_identifier_start(c) || is_digit(c); }

int digit_value(char c) {
  if (is_digit(c)) return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return c - 'A' + 10;
}

/// A character for an error message: itself when printable, else \xNN.
std::string printable(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x20 && byte < 0x7f) return std::string(1, c);
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
  return buffer;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::vector<IdlToken> run() {
    std::vector<IdlToken> tokens;
    while (skip_blanks_and_comments()) tokens.push_back(next_token());
    IdlToken end;
    end.line = line_;
    end.column = column_;
    tokens.push_back(end);
    return tokens;
  }

 private:
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  bool at_end() const { return pos_ >= text_.size(); }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
      line_has_token_ = false;
    } else {
      ++column_;
    }
    ++pos_;
  }

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw IdlError(source_, line, column, message);
  }

  /// Skips to the next token; false at the end of the text.
  bool skip_blanks_and_comments() {
    while (!at_end()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (!at_end() && peek() != '\n') advance();
      } else if (c == '/' && peek(1) == '*') {
        const int line = line_;
        const int column = column_;
        advance();
        advance();
        while (!at_end() && !(peek() == '*' && peek(1) == '/')) advance();
        if (at_end()) fail(line, column, "unterminated comment '/*'");
        advance();
        advance();
      } else if (c == '#' && !line_has_token_) {
        while (!at_end() && peek() != '\n') advance();
      } else {
        return true;
      }
    }
    return false;
  }

  IdlToken next_token() {
    IdlToken token;
    token.line = line_;
    token.column = column_;
    line_has_token_ = true;
    const std::size_t start = pos_;
    const char c = peek();
    if (is_identifier_start(c) && !(c == 'L' && (peek(1) == '"' || peek(1) == '\''))) {
      while (is_identifier_char(peek())) advance();
      token.kind = IdlToken::Kind::kIdentifier;
    } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
      lex_number(token);
    } else if (c == '"' || c == '\'' || c == 'L') {
      lex_quoted(token);
    } else {
      lex_punctuation(token);
    }
    token.text = std::string(text_.substr(start, pos_ - start));
    return token;
  }

  void lex_number(IdlToken& token) {
    token.kind = IdlToken::Kind::kInteger;
    if (peek() == '0' && (peek(1) == 'x' || peek(1) == 'X')) {
      advance();
      advance();
      if (!is_hex_digit(peek())) fail(token.line, token.column, "expected hexadecimal digits after '0x'");
      while (is_hex_digit(peek())) accumulate(token, 16, digit_value(peek()));
      return;
    }
    const std::size_t start = pos_;
    while (is_digit(peek())) advance();
    bool is_float = false;
    if (peek() == '.') {
      is_float = true;
      advance();
      while (is_digit(peek())) advance();
    }
    if (peek() == 'e' || peek() == 'E') {
      is_float = true;
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (!is_digit(peek())) fail(token.line, token.column, "expected digits in the exponent");
      while (is_digit(peek())) advance();
    }
    if (peek() == 'd' || peek() == 'D') {
      is_float = true;  // fixed-point literal; only ever recorded as text
      advance();
    }
    if (is_float) {
      token.kind = IdlToken::Kind::kFloat;
      return;
    }
    // Integer: leading 0 means octal.
    const std::string_view digits = text_.substr(start, pos_ - start);
    const int base = digits.size() > 1 && digits[0] == '0' ? 8 : 10;
    for (char digit : digits) {
      if (digit_value(digit) >= base)
        fail(token.line, token.column, "invalid digit '" + printable(digit) + "' in octal literal");
      if (token.integer > (UINT64_MAX - digit_value(digit)) / base) {
        fail(token.line, token.column, "integer literal '" + std::string(digits) + "' exceeds 2^64 - 1");
      }
      token.integer = token.integer * base + digit_value(digit);
    }
  }

  void accumulate(IdlToken& token, int base, int digit) {
    if (token.integer > (UINT64_MAX - digit) / base)
      fail(token.line, token.column, "integer literal exceeds 2^64 - 1");
    token.integer = token.integer * base + digit;
    advance();
  }

  void lex_quoted(IdlToken& token) {
    if (peek() == 'L') advance();
    const char quote = peek();
    token.kind = quote == '"' ? IdlToken::Kind::kString : IdlToken::Kind::kChar;
    advance();
    while (!at_end() && peek() != quote && peek() != '\n') {
      if (peek() == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') advance();
      advance();
    }
    if (at_end() || peek() == '\n') {
      fail(token.line, token.column,
           quote == '"' ? "unterminated string literal" : "unterminated character literal");
    }
    advance();
  }

  void lex_punctuation(IdlToken& token) {
    token.kind = IdlToken::Kind::kPunct;
    const char c = peek();
    const char next = peek(1);
    if ((c == ':' && next == ':') || (c == '<' && next == '<') || (c == '>' && next == '>')) {
      advance();
      advance();
      return;
    }
    static constexpr std::string_view kSingle = "{}()[]<>;:,=@+-*/%&|^~";
    if (kSingle.find(c) == std::string_view::npos) {
      fail(token.line, token.column, "unexpected character '" + printable(c) + "'");
    }
    advance();
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  bool line_has_token_ = false;  ///< a token started on the current line (so '#' is not a directive)
};

}  // namespace

std::vector<IdlToken> tokenize_idl(std::string_view text, const std::string& source) {
  return Lexer(text, source).run();
}

}  // namespace flisp::introspection

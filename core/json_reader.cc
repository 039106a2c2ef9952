#include "core/json_reader.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace flisp::core {

namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  JsonNode document() {
    JsonNode node = value();
    skip_space();
    if (at_ != text_.size()) fail("text after the document");
    return node;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(at_));
  }
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool take(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("expected '") + c + "'");
  }
  bool take_word(const std::string& word) {
    if (text_.compare(at_, word.size(), word) != 0) return false;
    at_ += word.size();
    return true;
  }

  std::string string() {
    expect('"');
    std::string out;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c == '\\') {
        if (at_ >= text_.size()) fail("unfinished escape");
        const char e = text_[at_++];
        if (e == 'n') c = '\n';
        else if (e == 't') c = '\t';
        else if (e == '"' || e == '\\' || e == '/') c = e;
        else if (e == 'u' && at_ + 4 <= text_.size()) {
          c = static_cast<char>(std::strtol(text_.substr(at_, 4).c_str(), nullptr, 16));
          at_ += 4;
        } else {
          fail("unknown escape");
        }
      }
      out += c;
    }
    expect('"');
    return out;
  }

  JsonNode value() {
    skip_space();
    JsonNode node;
    if (at_ >= text_.size()) fail("unexpected end");
    const char c = text_[at_];
    if (c == '{') {
      node.kind = JsonNode::Kind::kObject;
      ++at_;
      if (take('}')) return node;
      do {
        skip_space();
        const std::string key = string();
        expect(':');
        node.members[key] = value();
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      node.kind = JsonNode::Kind::kArray;
      ++at_;
      if (take(']')) return node;
      do node.elements.push_back(value());
      while (take(','));
      expect(']');
    } else if (c == '"') {
      node.kind = JsonNode::Kind::kString;
      node.text = string();
    } else if (take_word("true")) {
      node.kind = JsonNode::Kind::kBool;
      node.boolean = true;
    } else if (take_word("false")) {
      node.kind = JsonNode::Kind::kBool;
    } else if (take_word("null")) {
      node.kind = JsonNode::Kind::kNull;
    } else {
      char* end = nullptr;
      node.number = std::strtod(text_.c_str() + at_, &end);
      if (end == text_.c_str() + at_) fail("not a value");
      node.kind = JsonNode::Kind::kNumber;
      at_ = static_cast<std::size_t>(end - text_.c_str());
    }
    return node;
  }

  const std::string& text_;
  std::size_t at_ = 0;
};

}  // namespace

const JsonNode& JsonNode::at(const std::string& path) const {
  const JsonNode* node = this;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const auto it = node->members.find(key);
    if (node->kind != Kind::kObject || it == node->members.end()) {
      throw std::runtime_error("JSON: no field '" + key + "' on the way to '" + path + "'");
    }
    node = &it->second;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *node;
}

JsonNode parse_json(const std::string& text) { return Parser(text).document(); }

}  // namespace flisp::core

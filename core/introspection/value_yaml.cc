// to_yaml: block YAML in the style of `ros2 topic echo`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "core/introspection/render_text.h"
#include "core/introspection/value_render.h"

namespace flisp::introspection {

namespace {

bool is_plain_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_./-+()=@, ").find(c) != std::string_view::npos;
}

/// True when `text` reads back as this same string without quotes, in YAML 1.1
/// (PyYAML, as ros2 uses) and 1.2: no indicators, not number-like, no keyword.
bool is_plain_safe(std::string_view text) {
  if (text.empty() || text.back() == ' ') return false;
  const char first = text.front();
  if (!((first >= 'a' && first <= 'z') || (first >= 'A' && first <= 'Z') || first == '_' || first == '/')) {
    return false;
  }
  for (char c : text) {
    if (!is_plain_char(c)) return false;
  }
  std::string lower;
  for (char c : text) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  for (std::string_view keyword : {"y", "n", "yes", "no", "on", "off", "true", "false", "null"}) {
    if (lower == keyword) return false;
  }
  return true;
}

std::string yaml_string(std::string_view text) {
  if (text.empty()) return "''";
  if (is_plain_safe(text)) return std::string(text);
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    const std::size_t length = byte >= 0x80 ? utf8_sequence_length(text, i) : 1;
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (byte < 0x20 || byte == 0x7f || length == 0) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      out += escape;
    } else {
      out.append(text, i, length);
      i += length;
      continue;
    }
    ++i;
  }
  return out + "\"";
}

std::string yaml_float(double value, bool single) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return format_float(value, single);
}

class YamlWriter {
 public:
  explicit YamlWriter(const RenderOptions& options) : options_(options) {}

  std::string render(const Value& value) {
    if (is_block(value)) {
      write_block(value, 0);
    } else {
      out_ += inline_text(value) + "\n";
    }
    return std::move(out_);
  }

 private:
  /// Values written over several lines: non-empty structs and lists.
  bool is_block(const Value& value) const {
    switch (value.kind()) {
      case Value::Kind::kStruct: return !value.fields().empty();
      case Value::Kind::kArray: return !value.elements().empty();
      case Value::Kind::kBytes: return !options_.bytes_as_summary && !value.as_bytes().empty();
      default: return false;
    }
  }

  std::string inline_text(const Value& value) const {
    switch (value.kind()) {
      case Value::Kind::kBool: return value.as_bool() ? "true" : "false";
      case Value::Kind::kInt: return std::to_string(value.as_int());
      case Value::Kind::kUint: return std::to_string(value.as_uint());
      case Value::Kind::kFloat: return yaml_float(value.as_double(), value.is_single_precision());
      case Value::Kind::kString: return yaml_string(value.as_string());
      case Value::Kind::kEnum:
        return yaml_string(value.enum_name()) + "  # " + std::to_string(value.enum_number());
      case Value::Kind::kBytes:
        return options_.bytes_as_summary ? "<" + std::to_string(value.as_bytes().size()) + " bytes>" : "[]";
      case Value::Kind::kArray: return "[]";
      case Value::Kind::kStruct: return "{}";
    }
    return "";
  }

  /// The start of a new line: `indent` spaces, or what a list item left pending.
  std::string take_prefix(std::size_t indent) {
    std::string prefix = pending_.empty() ? std::string(indent, ' ') : std::move(pending_);
    pending_.clear();
    return prefix;
  }

  void write_block(const Value& value, std::size_t indent) {
    if (value.kind() == Value::Kind::kStruct) {
      for (const Field& field : value.fields()) write_field(field, indent);
      return;
    }
    const std::size_t count =
        value.kind() == Value::Kind::kBytes ? value.as_bytes().size() : value.elements().size();
    const std::size_t shown =
        options_.max_array_elements == 0 ? count : std::min(count, options_.max_array_elements);
    for (std::size_t i = 0; i < shown; ++i) {
      if (value.kind() == Value::Kind::kBytes) {
        out_ += take_prefix(indent) + "- " + std::to_string(value.as_bytes()[i]) + "\n";
      } else {
        write_item(value.elements()[i], indent);
      }
    }
    if (shown < count)
      out_ += take_prefix(indent) + "- " + yaml_string(more_elements_text(count - shown)) + "\n";
  }

  void write_item(const Value& value, std::size_t indent) {
    std::string prefix = take_prefix(indent) + "- ";
    if (!is_block(value)) {
      out_ += prefix + inline_text(value) + "\n";
      return;
    }
    pending_ = std::move(prefix);  // the item's first line continues after "- "
    write_block(value, indent + 2);
  }

  void write_field(const Field& field, std::size_t indent) {
    const std::string prefix = take_prefix(indent) + field.name + ":";
    if (!is_block(field.value)) {
      out_ += prefix + " " + inline_text(field.value) + "\n";
      return;
    }
    out_ += prefix + "\n";
    // Struct fields indent; list items stay at the key's indentation (as ros2 prints).
    write_block(field.value, field.value.kind() == Value::Kind::kStruct ? indent + 2 : indent);
  }

  const RenderOptions& options_;
  std::string out_;
  std::string pending_;
};

}  // namespace

std::string to_yaml(const Value& value, const RenderOptions& options) {
  return YamlWriter(options).render(value);
}

}  // namespace flisp::introspection

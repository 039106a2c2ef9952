// to_json: compact JSON for the browser monitor.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "core/introspection/render_text.h"
#include "core/introspection/value_render.h"

namespace flisp::introspection {

namespace {

void append_json_string(std::string& out, std::string_view text) {
  out += '"';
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
    } else if (byte < 0x20 || length == 0) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", byte);
      out += escape;
    } else {
      out.append(text, i, length);
      i += length;
      continue;
    }
    ++i;
  }
  out += '"';
}

class JsonWriter {
 public:
  explicit JsonWriter(const RenderOptions& options) : options_(options) {}

  std::string render(const Value& value) {
    write(value);
    return std::move(out_);
  }

 private:
  std::size_t shown(std::size_t count) const {
    return options_.max_array_elements == 0 ? count : std::min(count, options_.max_array_elements);
  }

  void write_more(std::size_t count, std::size_t shown_count) {
    if (shown_count == count) return;
    if (shown_count != 0) out_ += ',';
    append_json_string(out_, more_elements_text(count - shown_count));
  }

  void write(const Value& value) {
    switch (value.kind()) {
      case Value::Kind::kBool: out_ += value.as_bool() ? "true" : "false"; return;
      case Value::Kind::kInt: out_ += std::to_string(value.as_int()); return;
      case Value::Kind::kUint: out_ += std::to_string(value.as_uint()); return;
      case Value::Kind::kFloat: write_float(value.as_double(), value.is_single_precision()); return;
      case Value::Kind::kString: append_json_string(out_, value.as_string()); return;
      case Value::Kind::kEnum: append_json_string(out_, value.enum_name()); return;
      case Value::Kind::kBytes: write_bytes(value.as_bytes()); return;
      case Value::Kind::kArray: write_array(value.elements()); return;
      case Value::Kind::kStruct: write_struct(value.fields()); return;
    }
  }

  void write_float(double value, bool single) {
    if (std::isnan(value)) {
      out_ += "\"NaN\"";
    } else if (std::isinf(value)) {
      out_ += value > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    } else {
      out_ += format_float(value, single);
    }
  }

  void write_bytes(const std::vector<std::uint8_t>& bytes) {
    if (options_.bytes_as_summary) {
      append_json_string(out_, "<" + std::to_string(bytes.size()) + " bytes>");
      return;
    }
    out_ += '[';
    const std::size_t count = shown(bytes.size());
    for (std::size_t i = 0; i < count; ++i) out_ += (i ? "," : "") + std::to_string(bytes[i]);
    write_more(bytes.size(), count);
    out_ += ']';
  }

  void write_array(const std::vector<Value>& elements) {
    out_ += '[';
    const std::size_t count = shown(elements.size());
    for (std::size_t i = 0; i < count; ++i) {
      if (i != 0) out_ += ',';
      write(elements[i]);
    }
    write_more(elements.size(), count);
    out_ += ']';
  }

  void write_struct(const std::vector<Field>& fields) {
    out_ += '{';
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i != 0) out_ += ',';
      append_json_string(out_, fields[i].name);
      out_ += ':';
      write(fields[i].value);
    }
    out_ += '}';
  }

  const RenderOptions& options_;
  std::string out_;
};

}  // namespace

std::string to_json(const Value& value, const RenderOptions& options) {
  return JsonWriter(options).render(value);
}

}  // namespace flisp::introspection

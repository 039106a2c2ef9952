#include "components/mission_monitor/json_value.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace flisp::mission {

namespace {

std::string quoted(const std::string& value) {
  std::string out = "\"";
  for (const char c : value) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", byte);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

Json Json::number(double value) {
  if (!std::isfinite(value)) return Json(Kind::kScalar, "null");
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return Json(Kind::kScalar, text);
}

Json Json::count(std::uint64_t value) { return Json(Kind::kScalar, std::to_string(value)); }
Json Json::boolean(bool value) { return Json(Kind::kScalar, value ? "true" : "false"); }
Json Json::text(const std::string& value) { return Json(Kind::kScalar, quoted(value)); }
Json Json::object() { return Json(Kind::kObject); }
Json Json::array() { return Json(Kind::kArray); }

Json& Json::set(const std::string& key, Json value) {
  keys_.push_back(key);
  values_.push_back(std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  values_.push_back(std::move(value));
  return *this;
}

std::string Json::render() const {
  std::string out;
  render_into(out, "");
  return out + "\n";
}

void Json::render_into(std::string& out, const std::string& indent) const {
  if (kind_ == Kind::kScalar) {
    out += scalar_;
    return;
  }
  const bool object = kind_ == Kind::kObject;
  if (values_.empty()) {
    out += object ? "{}" : "[]";
    return;
  }
  bool flat = !object;  // an array of scalars stays on one line
  for (const Json& value : values_) flat = flat && value.kind_ == Kind::kScalar;
  const std::string inner = indent + "  ";
  out += object ? "{" : "[";
  for (std::size_t i = 0; i < values_.size(); ++i) {
    out += i == 0 ? "" : ",";
    out += flat ? (i == 0 ? "" : " ") : "\n" + inner;
    if (object) out += quoted(keys_[i]) + ": ";
    values_[i].render_into(out, inner);
  }
  out += flat ? "" : "\n" + indent;
  out += object ? "}" : "]";
}

}  // namespace flisp::mission

#include "core/introspection/cdr_decoder.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/introspection/cdr_reader.h"

namespace flisp::introspection {

DecodeError::DecodeError(const std::string& path, std::size_t offset, const std::string& problem)
    : std::runtime_error(path + ": " + problem + " at offset " + std::to_string(offset)),
      path_(path),
      offset_(offset),
      problem_(problem) {}

namespace {

/// Appends the UTF-8 encoding of `code_point`; false if it is not a Unicode scalar value.
bool append_utf8(std::uint32_t code_point, std::string& out) {
  if (code_point > 0x10ffff || (code_point >= 0xd800 && code_point <= 0xdfff)) return false;
  if (code_point < 0x80) {
    out += static_cast<char>(code_point);
  } else if (code_point < 0x800) {
    out += static_cast<char>(0xc0 | (code_point >> 6));
    out += static_cast<char>(0x80 | (code_point & 0x3f));
  } else if (code_point < 0x10000) {
    out += static_cast<char>(0xe0 | (code_point >> 12));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (code_point & 0x3f));
  } else {
    out += static_cast<char>(0xf0 | (code_point >> 18));
    out += static_cast<char>(0x80 | ((code_point >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (code_point & 0x3f));
  }
  return true;
}

std::string encapsulation_name(std::uint16_t id) {
  switch (id) {
    case 0x0002: return "PL_CDR_BE";
    case 0x0003: return "PL_CDR_LE";
    case 0x0006: return "CDR2_BE";
    case 0x0007: return "CDR2_LE";
    case 0x0008: return "D_CDR2_BE";
    case 0x0009: return "D_CDR2_LE";
    case 0x000a: return "PL_CDR2_BE";
    case 0x000b: return "PL_CDR2_LE";
    default: return "unknown";
  }
}

std::string hex16(std::uint16_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text = "0x";
  for (int shift = 12; shift >= 0; shift -= 4) text += kDigits[(value >> shift) & 0xf];
  return text;
}

class Decoder {
 public:
  Decoder(const CdrReader& reader, std::string root, std::size_t max_depth)
      : reader_(reader), root_(std::move(root)), max_depth_(max_depth) {}

  Value decode_struct(const StructDef& def) {
    const Level level(*this);
    // Base members first; walk the chain iteratively (it can be long).
    std::vector<const StructDef*> chain;
    for (const StructDef* s = &def; s != nullptr; s = s->base) chain.push_back(s);
    std::vector<Field> fields;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      if ((*it)->extensibility == Extensibility::kMutable) {
        fail(reader_.offset(),
             "struct " + (*it)->name + " is @mutable; its parameter-list encoding is not supported");
      }
      for (const Member& member : (*it)->members) {
        path_.push_back({&member.name, 0});
        fields.push_back({member.name, decode(*member.type)});
        path_.pop_back();
      }
    }
    return Value::from_struct(std::move(fields));
  }

 private:
  struct PathStep {
    const std::string* field;  ///< nullptr for an index step
    std::size_t index;
  };

  /// One level of nesting, limited by max_depth.
  class Level {
   public:
    explicit Level(Decoder& decoder) : decoder_(decoder) {
      if (++decoder_.depth_ > decoder_.max_depth_) {
        decoder_.fail(decoder_.reader_.offset(),
                      "nesting deeper than " + std::to_string(decoder_.max_depth_) + " levels");
      }
    }
    ~Level() { --decoder_.depth_; }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;

   private:
    Decoder& decoder_;
  };

  std::string path() const {
    std::string text = root_;
    for (const PathStep& step : path_) {
      text += step.field ? "." + *step.field : "[" + std::to_string(step.index) + "]";
    }
    return text;
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& problem) const {
    throw DecodeError(path(), offset, problem);
  }

  std::string remaining_text() const { return std::to_string(reader_.remaining()); }

  /// An aligned unsigned integer of `size` bytes; `at` receives its offset.
  std::uint64_t read_raw(std::size_t size, const char* what, std::size_t& at) {
    reader_.align(size);
    at = reader_.offset();
    std::uint64_t raw = 0;
    if (!reader_.read_unsigned(size, raw)) {
      fail(at,
           std::string(what) + " needs " + std::to_string(size) + " bytes, " + remaining_text() + " remain");
    }
    return raw;
  }

  std::uint32_t read_u32(const char* what, std::size_t& at) {
    return static_cast<std::uint32_t>(read_raw(4, what, at));
  }

  Value decode(const TypeSpec& type) {
    switch (type.kind) {
      case TypeSpec::Kind::kPrimitive: return decode_primitive(type.primitive);
      case TypeSpec::Kind::kString: return decode_string(type);
      case TypeSpec::Kind::kWstring: return decode_wstring(type);
      case TypeSpec::Kind::kSequence: return decode_sequence(type);
      case TypeSpec::Kind::kArray: return decode_array(type);
      case TypeSpec::Kind::kEnum: return decode_enum(*type.enum_def);
      case TypeSpec::Kind::kStruct: return decode_struct(*type.struct_def);
    }
    fail(reader_.offset(), "unknown type kind");
  }

  Value decode_primitive(Primitive primitive) {
    std::size_t at = 0;
    const std::uint64_t raw = read_raw(primitive_size(primitive), primitive_name(primitive), at);
    switch (primitive) {
      case Primitive::kBool:
        if (raw > 1) fail(at, "boolean byte " + std::to_string(raw) + " is neither 0 nor 1");
        return Value::from_bool(raw == 1);
      case Primitive::kChar: return Value::from_string(std::string(1, static_cast<char>(raw)));
      case Primitive::kWchar: {
        std::string text;
        if (!append_utf8(static_cast<std::uint32_t>(raw), text)) {
          fail(at, "wchar " + std::to_string(raw) + " is not a Unicode code point");
        }
        return Value::from_string(std::move(text));
      }
      case Primitive::kOctet:
      case Primitive::kUint8:
      case Primitive::kUint16:
      case Primitive::kUint32:
      case Primitive::kUint64: return Value::from_uint(raw);
      case Primitive::kInt8: return Value::from_int(static_cast<std::int8_t>(raw));
      case Primitive::kInt16: return Value::from_int(static_cast<std::int16_t>(raw));
      case Primitive::kInt32: return Value::from_int(static_cast<std::int32_t>(raw));
      case Primitive::kInt64: return Value::from_int(static_cast<std::int64_t>(raw));
      case Primitive::kFloat32: {
        const auto bits = static_cast<std::uint32_t>(raw);
        float value = 0;
        std::memcpy(&value, &bits, sizeof value);
        return Value::from_float(value);
      }
      case Primitive::kFloat64: {
        double value = 0;
        std::memcpy(&value, &raw, sizeof value);
        return Value::from_double(value);
      }
    }
    fail(at, "unknown primitive");
  }

  Value decode_string(const TypeSpec& type) {
    std::size_t at = 0;
    const std::uint32_t length = read_u32("string length", at);
    if (length > reader_.remaining()) {
      fail(at,
           "string length " + std::to_string(length) + " exceeds remaining " + remaining_text() + " bytes");
    }
    std::string text(length, '\0');
    reader_.read_bytes(text.data(), length);
    if (!text.empty() && text.back() == '\0') text.pop_back();
    if (type.bound != 0 && text.size() > type.bound) {
      fail(at, "string of " + std::to_string(text.size()) + " characters exceeds its bound " +
                   std::to_string(type.bound));
    }
    return Value::from_string(std::move(text));
  }

  Value decode_wstring(const TypeSpec& type) {
    std::size_t at = 0;
    const std::uint32_t count = read_u32("wstring length", at);
    if (count > reader_.remaining() / 4) {
      fail(at, "wstring length " + std::to_string(count) + " x 4 bytes exceeds remaining " +
                   remaining_text() + " bytes");
    }
    if (type.bound != 0 && count > type.bound) {
      fail(at, "wstring of " + std::to_string(count) + " characters exceeds its bound " +
                   std::to_string(type.bound));
    }
    std::string text;
    for (std::uint32_t i = 0; i < count; ++i) {
      std::size_t char_at = 0;
      const auto code_point = static_cast<std::uint32_t>(read_raw(4, "wchar", char_at));
      if (!append_utf8(code_point, text)) {
        fail(char_at, "wchar " + std::to_string(code_point) + " is not a Unicode code point");
      }
    }
    return Value::from_string(std::move(text));
  }

  Value decode_enum(const EnumDef& def) {
    std::size_t at = 0;
    const std::uint32_t number = read_u32("enum", at);
    const Enumerator* enumerator = def.find(number);
    if (enumerator == nullptr)
      fail(at, "value " + std::to_string(number) + " is not an enumerator of " + def.name);
    return Value::from_enum(enumerator->name, number);
  }

  Value decode_sequence(const TypeSpec& type) {
    const Level level(*this);
    std::size_t at = 0;
    const std::uint32_t count = read_u32("sequence count", at);
    if (type.bound != 0 && count > type.bound) {
      fail(at,
           "sequence count " + std::to_string(count) + " exceeds its bound " + std::to_string(type.bound));
    }
    const std::uint64_t min_size = std::max<std::uint64_t>(1, min_wire_size(*type.element));
    if (count != 0 && min_size > reader_.remaining() / count) {
      fail(at, "sequence count " + std::to_string(count) + " x " + std::to_string(min_size) +
                   " bytes minimum exceeds remaining " + remaining_text() + " bytes");
    }
    return decode_elements(*type.element, count);
  }

  Value decode_array(const TypeSpec& type) {
    const Level level(*this);
    return decode_elements(*type.element, type.length);
  }

  /// `count` elements of `element`, packed as bytes for octet and uint8.
  Value decode_elements(const TypeSpec& element, std::uint64_t count) {
    if (element.kind == TypeSpec::Kind::kPrimitive &&
        (element.primitive == Primitive::kOctet || element.primitive == Primitive::kUint8)) {
      if (count > reader_.remaining()) {
        fail(reader_.offset(), std::to_string(count) + " bytes needed, " + remaining_text() + " remain");
      }
      std::vector<std::uint8_t> bytes(count);
      reader_.read_bytes(bytes.data(), count);
      return Value::from_bytes(std::move(bytes));
    }
    std::vector<Value> elements;
    // A fixed array's length is not checked up front: reserve only what can fit,
    // and let a truncated array fail at its first missing element.
    if (count <= reader_.remaining() / std::max<std::uint64_t>(1, min_wire_size(element))) {
      elements.reserve(count);
    }
    for (std::uint64_t i = 0; i < count; ++i) {
      path_.push_back({nullptr, i});
      elements.push_back(decode(element));
      path_.pop_back();
    }
    return Value::from_array(std::move(elements));
  }

  CdrReader reader_;
  std::string root_;
  std::size_t max_depth_;
  std::size_t depth_ = 0;
  std::vector<PathStep> path_;
};

std::string unscoped(const std::string& name) {
  const std::size_t colon = name.rfind("::");
  return colon == std::string::npos ? name : name.substr(colon + 2);
}

}  // namespace

Value decode_cdr(const TypeTable& types, std::string_view type_name, const std::uint8_t* data,
                 std::size_t size, const DecodeOptions& options) {
  const StructDef& def = types.get_struct(type_name);
  const std::string root = unscoped(def.name);
  if (size < 4) {
    throw DecodeError(
        root, 0,
        "buffer of " + std::to_string(size) + " bytes is shorter than the 4-byte encapsulation header");
  }
  const auto encapsulation = static_cast<std::uint16_t>(data[0] << 8 | data[1]);
  if (encapsulation > 1) {
    throw DecodeError(root, 0,
                      "encapsulation " + hex16(encapsulation) + " (" + encapsulation_name(encapsulation) +
                          ") is not supported; only CDR_BE (0x0000) and CDR_LE (0x0001) are");
  }
  Decoder decoder(CdrReader(data, size, 4, encapsulation == 0), root, options.max_depth);
  return decoder.decode_struct(def);
}

}  // namespace flisp::introspection

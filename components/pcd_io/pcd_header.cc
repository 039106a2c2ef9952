#include "components/pcd_io/pcd_header.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/pcd_io/pcd_error.h"
#include "components/pcd_io/pcd_text.h"

namespace flisp::pcd {

const char* to_string(PcdEncoding encoding) {
  switch (encoding) {
    case PcdEncoding::ascii: return "ascii";
    case PcdEncoding::binary: return "binary";
    case PcdEncoding::binary_compressed: return "binary_compressed";
  }
  return "?";
}

std::string PcdField::type_text() const {
  std::string text = std::string(1, type) + std::to_string(size);
  if (count != 1) text += "x" + std::to_string(count);
  return text;
}

const PcdField* PcdHeader::find(std::string_view name) const {
  for (const PcdField& field : fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

std::string PcdHeader::field_names() const {
  std::string names;
  for (const PcdField& field : fields) names += (names.empty() ? "" : " ") + field.name;
  return names;
}

namespace {

constexpr const char* kKeywords =
    "VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA";
constexpr std::uint64_t kMaxCount = 1'000'000;
// PCL 1.13 indexes points and bytes of the decoded cloud with 32-bit integers.
constexpr std::uint64_t kMaxPclBytes = (std::uint64_t{1} << 31) - 1;

std::string ordinal_field(const PcdField& field, std::size_t index) {
  return "field " + std::to_string(index + 1) + " " + quoted(field.name);
}

class HeaderParser {
 public:
  HeaderParser(const std::uint8_t* data, std::size_t size, const std::string& file,
               const PcdLimits& limits)
      : text_(reinterpret_cast<const char*>(data), size), file_(file), limits_(limits) {}

  PcdHeader parse() {
    if (text_.empty()) throw PcdError({file_, 0, -1}, "the file is empty (0 bytes), not a PCD file");
    std::vector<std::string_view> tokens;
    std::size_t pos = 0;
    while (pos < text_.size()) {
      std::string_view line;
      pos = next_line(text_, pos, line);
      ++line_;
      if (line.empty()) continue;  // PCL skips empty lines
      split_tokens(line, tokens, max_tokens());
      if (tokens.empty()) {
        fail("a line of only spaces, tabs or carriage returns inside the header (PCL would end "
             "the header here)");
      }
      const std::string_view keyword = tokens[0];
      if (keyword[0] == '#') continue;
      if (keyword == "DATA") {
        on_data(tokens);
        header_.data_offset = pos;
        header_.data_line = line_ + 1;
        finish();
        return header_;
      }
      dispatch(keyword, tokens);
    }
    throw PcdError({file_, 0, static_cast<std::int64_t>(text_.size())},
                   "the header ends with the file, without a DATA line" +
                       std::string(points_line_ ? "" : " (nor POINTS)"));
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw PcdError({file_, line_, -1}, message);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    throw PcdError({file_, line, -1}, message);
  }

  void dispatch(std::string_view keyword, const std::vector<std::string_view>& tokens) {
    if (keyword == "VERSION") {
      once(version_line_, "VERSION");
    } else if (keyword == "FIELDS" || keyword == "COLUMNS") {
      on_fields(tokens);
    } else if (keyword == "SIZE") {
      on_size(tokens);
    } else if (keyword == "TYPE") {
      on_type(tokens);
    } else if (keyword == "COUNT") {
      on_count(tokens);
    } else if (keyword == "WIDTH") {
      once(width_line_, "WIDTH");
      header_.width = static_cast<std::uint32_t>(one_number(tokens, "WIDTH", kMaxUint32));
    } else if (keyword == "HEIGHT") {
      once(height_line_, "HEIGHT");
      header_.height = static_cast<std::uint32_t>(one_number(tokens, "HEIGHT", kMaxUint32));
    } else if (keyword == "VIEWPOINT") {
      on_viewpoint(tokens);
    } else if (keyword == "POINTS") {
      on_points(tokens);
    } else if (!fields_line_ && !version_line_) {
      fail("not a PCD file: the line starts with " + quoted(keyword) + " where a PCD header (" +
           kKeywords + " lines, '#' comments) is expected");
    } else {
      fail(quoted(keyword) + " is not a PCD header keyword (expected " + kKeywords + ")");
    }
  }

  void once(std::size_t& seen_line, const char* keyword) {
    if (seen_line) {
      fail(std::string("a second ") + keyword + " line (the first is line " +
           std::to_string(seen_line) + ")");
    }
    seen_line = line_;
  }

  // PCL sizes the cloud when it reads POINTS, so the field layout must be final by then.
  void before_points(const char* keyword) const {
    if (points_line_) {
      fail(std::string(keyword) + " after POINTS (line " + std::to_string(points_line_) +
           "): FIELDS, SIZE, TYPE and COUNT must come before POINTS");
    }
  }

  void after(std::size_t seen_line, const char* keyword, const char* needed) const {
    if (!seen_line) {
      fail(std::string(keyword) + " before " + needed +
           ": the header must give FIELDS, SIZE, TYPE, COUNT in this order");
    }
  }

  // A keyword and one more value than FIELDS may name: enough to tell "too many".
  std::size_t max_tokens() const { return std::max<std::size_t>(limits_.max_fields + 2, 9); }

  void expect_one_value_per_field(const std::vector<std::string_view>& tokens,
                                  const char* keyword) const {
    const std::size_t values = tokens.size() - 1;
    if (values != header_.fields.size()) {
      const std::string has = tokens.size() == max_tokens() ? "at least " : "";
      fail(std::string(keyword) + " has " + has + std::to_string(values) + " value" +
           (values == 1 ? "" : "s") + ", but FIELDS (line " + std::to_string(fields_line_) +
           ") names " + std::to_string(header_.fields.size()) + " field" +
           (header_.fields.size() == 1 ? "" : "s") + " (" + header_.field_names() + ")");
    }
  }

  void on_fields(const std::vector<std::string_view>& tokens) {
    once(fields_line_, "FIELDS");
    before_points("FIELDS");
    if (tokens.size() < 2) fail("FIELDS names no field");
    if (tokens.size() - 1 > limits_.max_fields) {
      fail("FIELDS names more than " + std::to_string(limits_.max_fields) +
           " fields (the limit)");
    }
    for (std::size_t i = 1; i < tokens.size(); ++i) {
      PcdField field;
      field.name = std::string(tokens[i]);
      header_.fields.push_back(field);
    }
  }

  void on_size(const std::vector<std::string_view>& tokens) {
    once(size_line_, "SIZE");
    after(fields_line_, "SIZE", "FIELDS");
    before_points("SIZE");
    expect_one_value_per_field(tokens, "SIZE");
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      std::uint64_t size = 0;
      if (!parse_unsigned(tokens[i + 1], 8, size) ||
          (size != 1 && size != 2 && size != 4 && size != 8)) {
        fail("SIZE " + quoted(tokens[i + 1]) + " of " + ordinal_field(header_.fields[i], i) +
             " is not 1, 2, 4 or 8 (bytes)");
      }
      header_.fields[i].size = static_cast<std::uint32_t>(size);
    }
  }

  void on_type(const std::vector<std::string_view>& tokens) {
    once(type_line_, "TYPE");
    after(size_line_, "TYPE", "SIZE");
    before_points("TYPE");
    expect_one_value_per_field(tokens, "TYPE");
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      PcdField& field = header_.fields[i];
      const std::string_view token = tokens[i + 1];
      const char type = token.size() == 1 ? static_cast<char>(token[0] & ~0x20) : '?';
      if (type != 'F' && type != 'I' && type != 'U' && type != 'B') {
        fail("TYPE " + quoted(token) + " of " + ordinal_field(field, i) +
             " is not F (float), I (signed), U (unsigned) or B (bool)");
      }
      const bool valid = type == 'F'   ? field.size == 4 || field.size == 8
                         : type == 'B' ? field.size == 1
                                       : true;
      if (!valid) {
        fail(ordinal_field(field, i) + " is TYPE " + std::string(1, type) + " with SIZE " +
             std::to_string(field.size) + " (line " + std::to_string(size_line_) +
             "): F takes SIZE 4 or 8, B takes 1, I and U take 1, 2, 4 or 8");
      }
      field.type = type;
    }
  }

  void on_count(const std::vector<std::string_view>& tokens) {
    once(count_line_, "COUNT");
    after(type_line_, "COUNT", "TYPE");
    before_points("COUNT");
    expect_one_value_per_field(tokens, "COUNT");
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      std::uint64_t count = 0;
      if (!parse_unsigned(tokens[i + 1], kMaxCount, count) || count == 0) {
        fail("COUNT " + quoted(tokens[i + 1]) + " of " + ordinal_field(header_.fields[i], i) +
             " is not a whole number from 1 to " + std::to_string(kMaxCount));
      }
      header_.fields[i].count = static_cast<std::uint32_t>(count);
    }
  }

  std::uint64_t one_number(const std::vector<std::string_view>& tokens, const char* keyword,
                           std::uint64_t max) const {
    std::uint64_t value = 0;
    if (tokens.size() != 2 || !parse_unsigned(tokens[1], max, value)) {
      fail(std::string(keyword) + " needs one whole number from 0 to " + std::to_string(max) +
           (tokens.size() == 2 ? ", not " + quoted(tokens[1])
                               : ", got " + std::to_string(tokens.size() - 1) + " values"));
    }
    return value;
  }

  void on_viewpoint(const std::vector<std::string_view>& tokens) {
    once(viewpoint_line_, "VIEWPOINT");
    if (tokens.size() != 8) {
      fail("VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz), got " +
           std::to_string(tokens.size() - 1));
    }
    for (std::size_t i = 0; i < 7; ++i) {
      // PCL reads these with operator>>(float&): plain decimals in float's normal range.
      const std::string_view token = tokens[i + 1];
      double value = 0.0;
      const bool decimal = token.find_first_not_of("0123456789+-.eE") == std::string_view::npos;
      if (!decimal || !parse_number(token, value) ||
          std::abs(value) > std::numeric_limits<float>::max() ||
          (value != 0.0 && std::abs(value) < std::numeric_limits<float>::min())) {
        fail("VIEWPOINT value " + std::to_string(i + 1) + " " + quoted(token) +
             " is not a decimal number in float's range");
      }
      header_.viewpoint[i] = value;
    }
  }

  void on_points(const std::vector<std::string_view>& tokens) {
    once(points_line_, "POINTS");
    after(type_line_, "POINTS", "TYPE");
    header_.points = one_number(tokens, "POINTS", kMaxUint32);
  }

  void on_data(const std::vector<std::string_view>& tokens) {
    data_line_ = line_;
    if (!fields_line_) fail("DATA before FIELDS: the header names no field");
    if (!points_line_) fail("DATA before POINTS: the header does not say how many points follow");
    if (tokens.size() != 2) {
      fail("DATA needs one of ascii, binary, binary_compressed, got " +
           std::to_string(tokens.size() - 1) + " values");
    }
    if (tokens[1] == "ascii") {
      header_.encoding = PcdEncoding::ascii;
    } else if (tokens[1] == "binary") {
      header_.encoding = PcdEncoding::binary;
    } else if (tokens[1] == "binary_compressed") {
      header_.encoding = PcdEncoding::binary_compressed;
    } else {
      fail("DATA " + quoted(tokens[1]) + " is not ascii, binary or binary_compressed");
    }
  }

  // Cross-checks once the whole header is read.
  void finish() {
    std::uint64_t offset = 0;
    for (PcdField& field : header_.fields) {
      field.offset = static_cast<std::uint32_t>(std::min<std::uint64_t>(offset, kMaxUint32));
      offset += field.bytes();
    }
    header_.point_bytes = offset;
    if (offset > limits_.max_point_bytes) {
      fail_at(count_line_ ? count_line_ : size_line_,
              "a point is " + std::to_string(offset) +
                  " bytes (the sum of SIZE x COUNT), more than the limit of " +
                  std::to_string(limits_.max_point_bytes));
    }
    check_dimensions();
    check_xyz();
    const std::uint64_t max_bytes = std::min(limits_.max_cloud_bytes, kMaxPclBytes);
    if (header_.points > max_bytes / std::max<std::uint64_t>(header_.point_bytes, 1)) {
      fail_at(points_line_, "POINTS " + std::to_string(header_.points) + " x " +
                                std::to_string(header_.point_bytes) + "-byte points = " +
                                std::to_string(header_.cloud_bytes()) +
                                " bytes, more than the limit of " + std::to_string(max_bytes));
    }
    if (header_.encoding == PcdEncoding::binary_compressed && header_.find("_")) {
      fail_at(data_line_, "binary_compressed data with a padding field '_' (PCL's writer never "
                          "writes one, and PCL's reader misplaces the fields after it)");
    }
  }

  void check_dimensions() {
    if (!width_line_ && !height_line_) {  // PCD v0.5: POINTS only
      header_.width = static_cast<std::uint32_t>(header_.points);
      header_.height = 1;
      return;
    }
    if (!width_line_) fail_at(height_line_, "HEIGHT without WIDTH");
    if (!height_line_) header_.height = 1;
    const std::uint64_t product = std::uint64_t{header_.width} * header_.height;
    if (product != header_.points) {
      fail_at(points_line_, "POINTS " + std::to_string(header_.points) + " differs from WIDTH " +
                                std::to_string(header_.width) + " x HEIGHT " +
                                std::to_string(header_.height) + " = " + std::to_string(product));
    }
  }

  void check_xyz() const {
    for (const char* name : {"x", "y", "z"}) {
      std::size_t first = header_.fields.size();
      for (std::size_t i = 0; i < header_.fields.size(); ++i) {
        if (header_.fields[i].name != name) continue;
        if (first != header_.fields.size()) {
          fail_at(fields_line_, std::string("field '") + name + "' appears twice (fields " +
                                    std::to_string(first + 1) + " and " + std::to_string(i + 1) +
                                    ")");
        }
        first = i;
      }
      if (first == header_.fields.size()) {
        fail_at(fields_line_, std::string("no '") + name + "' field (fields: " +
                                  header_.field_names() + "); the planner needs x, y and z");
      }
      const PcdField& field = header_.fields[first];
      if (field.type != 'F' || field.count != 1) {
        fail_at(field.count != 1 ? count_line_ : type_line_,
                std::string("field '") + name + "' is " + field.type_text() +
                    "; x, y and z must be F4 (float32) or F8 (float64) with COUNT 1");
      }
    }
  }

  static constexpr std::uint64_t kMaxUint32 = std::numeric_limits<std::uint32_t>::max();

  std::string_view text_;
  const std::string& file_;
  const PcdLimits& limits_;
  std::size_t line_ = 0;
  PcdHeader header_;
  std::size_t version_line_ = 0, fields_line_ = 0, size_line_ = 0, type_line_ = 0,
              count_line_ = 0, width_line_ = 0, height_line_ = 0, viewpoint_line_ = 0,
              points_line_ = 0, data_line_ = 0;
};

}  // namespace

PcdHeader parse_pcd_header(const std::uint8_t* data, std::size_t size, const std::string& file,
                           const PcdLimits& limits) {
  return HeaderParser(data, size, file, limits).parse();
}

}  // namespace flisp::pcd

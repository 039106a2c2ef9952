#include "components/pcd_io/pcd_data_check.h"

#include <cmath>
#include <string_view>
#include <vector>

#include "components/pcd_io/pcd_error.h"
#include "components/pcd_io/pcd_text.h"

namespace flisp::pcd {

namespace {

// LZF's densest code: 3 bytes for a back reference of 264 bytes.
constexpr std::uint64_t kMaxLzfRatio = 88;

std::string bytes_text(std::uint64_t bytes) {
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

std::string points_text(const PcdHeader& header) {
  return "POINTS " + std::to_string(header.points) + " x " + std::to_string(header.point_bytes) +
         "-byte points = " + bytes_text(header.cloud_bytes());
}

void check_binary(const PcdHeader& header, std::size_t size, const std::string& file) {
  const std::uint64_t available = size - header.data_offset;
  if (available < header.cloud_bytes()) {
    throw PcdError({file, 0, static_cast<std::int64_t>(header.data_offset)},
                   "binary data is truncated: " + points_text(header) +
                       " after the header, the file has " + bytes_text(available) +
                       " (it ends at byte " + std::to_string(size) + ")");
  }
}

std::uint32_t read_u32(const std::uint8_t* bytes) {
  // PCD stores the sizes in the writer's byte order, little-endian in practice.
  return std::uint32_t{bytes[0]} | std::uint32_t{bytes[1]} << 8 | std::uint32_t{bytes[2]} << 16 |
         std::uint32_t{bytes[3]} << 24;
}

void check_compressed(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
                      const std::string& file) {
  const std::uint64_t available = size - header.data_offset;
  const PcdLocation at{file, 0, static_cast<std::int64_t>(header.data_offset)};
  if (available < 8) {
    throw PcdError(at, "binary_compressed data is truncated: its 8-byte size prefix "
                       "(compressed and uncompressed size) needs 8 bytes after the header, the "
                       "file has " + bytes_text(available));
  }
  const std::uint32_t compressed = read_u32(data + header.data_offset);
  const std::uint32_t uncompressed = read_u32(data + header.data_offset + 4);
  if (uncompressed != header.cloud_bytes()) {
    throw PcdError(at, "the binary_compressed block says it decompresses to " +
                           bytes_text(uncompressed) + ", but the header declares " +
                           points_text(header));
  }
  if (compressed == 0) {
    throw PcdError(at, "the binary_compressed block declares 0 compressed bytes for " +
                           bytes_text(uncompressed));
  }
  if (compressed > available - 8) {
    throw PcdError(at, "binary_compressed data is truncated: the block declares " +
                           bytes_text(compressed) + " after its 8-byte prefix, the file has " +
                           bytes_text(available - 8) + " (it ends at byte " +
                           std::to_string(size) + ")");
  }
  if (uncompressed > kMaxLzfRatio * compressed) {
    throw PcdError(at, "the binary_compressed block is corrupt: " + bytes_text(compressed) +
                           " of LZF data cannot decompress to " + bytes_text(uncompressed) +
                           " (LZF expands at most " + std::to_string(kMaxLzfRatio) + " times)");
  }
}

// The largest magnitude a double may have and still convert to a finite float
// (by rounding down to FLT_MAX).
constexpr double kFloatLimit = 0x1.ffffffp127;

bool fits(double value, const PcdField& field) {
  switch (field.type) {
    case 'F':
      return field.size == 8 || !std::isfinite(value) || std::abs(value) < kFloatLimit;
    case 'B':
      return true;
    case 'I': {
      const double limit = std::ldexp(1.0, static_cast<int>(field.size) * 8 - 1);
      return value > -limit - 1.0 && value < limit;  // NaN fails
    }
    default: {  // 'U'
      const double limit = std::ldexp(1.0, static_cast<int>(field.size) * 8);
      return value > -1.0 && value < limit;
    }
  }
}

class AsciiChecker {
 public:
  AsciiChecker(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
               const std::string& file)
      : header_(header),
        text_(reinterpret_cast<const char*>(data) + header.data_offset, size - header.data_offset),
        file_(file) {
    for (const PcdField& field : header.fields) {
      for (std::uint32_t c = 0; c < field.count; ++c) element_field_.push_back(&field);
    }
  }

  void check() {
    std::vector<std::string_view> tokens;
    std::size_t line_number = header_.data_line;
    std::size_t pos = 0;
    std::uint64_t points = 0;
    for (; pos < text_.size() && points < header_.points; ++line_number) {
      std::string_view line;
      pos = next_line(text_, pos, line);
      if (line.empty()) continue;
      split_tokens(line, tokens, element_field_.size() + 1);
      ++points;
      check_point(tokens, line_number, points);
    }
    if (points < header_.points) {
      throw PcdError({file_, line_number, -1},
                     "the ascii data ends after " + std::to_string(points) + " of the " +
                         std::to_string(header_.points) + " points POINTS declares");
    }
    for (; pos < text_.size(); ++line_number) {
      std::string_view line;
      pos = next_line(text_, pos, line);
      split_tokens(line, tokens, 1);
      if (!tokens.empty()) {
        throw PcdError({file_, line_number, -1},
                       "more ascii data after the " + std::to_string(header_.points) +
                           " points POINTS declares");
      }
    }
  }

 private:
  void check_point(const std::vector<std::string_view>& tokens, std::size_t line_number,
                   std::uint64_t point) const {
    if (tokens.size() != element_field_.size()) {
      const bool more = tokens.size() > element_field_.size();
      throw PcdError({file_, line_number, -1},
                     "point " + std::to_string(point) + " has " + (more ? "more than " : "") +
                         std::to_string(more ? element_field_.size() : tokens.size()) +
                         " values, expected " + std::to_string(element_field_.size()) +
                         " (FIELDS " + header_.field_names() + ")");
    }
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const PcdField& field = *element_field_[i];
      if (field.name == "_") continue;  // padding: PCL skips it
      double value = 0.0;
      if (!parse_number(tokens[i], value)) {
        throw PcdError({file_, line_number, -1}, "value " + std::to_string(i + 1) + " " +
                                                     quoted(tokens[i]) + " (field '" +
                                                     field.name + "') is not a number");
      }
      if (!fits(value, field)) {
        throw PcdError({file_, line_number, -1},
                       "value " + std::to_string(i + 1) + " " + quoted(tokens[i]) +
                           " (field '" + field.name + "') does not fit its type " +
                           field.type + std::to_string(field.size));
      }
    }
  }

  const PcdHeader& header_;
  std::string_view text_;
  const std::string& file_;
  std::vector<const PcdField*> element_field_;
};

}  // namespace

void check_pcd_data(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
                    const std::string& file) {
  if (header.points == 0) return;
  switch (header.encoding) {
    case PcdEncoding::binary: check_binary(header, size, file); return;
    case PcdEncoding::binary_compressed: check_compressed(header, data, size, file); return;
    case PcdEncoding::ascii: AsciiChecker(header, data, size, file).check(); return;
  }
}

}  // namespace flisp::pcd

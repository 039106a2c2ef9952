// The header of a PCD file (v0.5-0.7), parsed and checked before PCL sees the
// file: PCL's reader trusts the header's numbers (it allocates POINTS x point
// size, reads as many bytes as the header claims, decompresses into a buffer of
// the size the data says), so every number is checked here against the others,
// against the file's size and against PcdLimits. No PCL headers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flisp::pcd {

enum class PcdEncoding { ascii, binary, binary_compressed };
/// "ascii", "binary", "binary_compressed" (as written after DATA).
const char* to_string(PcdEncoding encoding);

/// Upper bounds on what a file may ask for; a file beyond them is refused.
struct PcdLimits {
  std::uint64_t max_file_bytes = std::uint64_t{4} << 30;
  /// POINTS x point size, the decoded cloud PCL allocates (at most 2^31 - 1:
  /// PCL 1.13 indexes points with 32-bit integers).
  std::uint64_t max_cloud_bytes = std::uint64_t{1} << 30;
  std::size_t max_fields = 1024;
  std::uint64_t max_point_bytes = std::uint64_t{1} << 20;
};

/// One FIELDS entry with its SIZE, TYPE and COUNT.
struct PcdField {
  std::string name;
  char type = 'F';          ///< 'F' float, 'I' signed, 'U' unsigned, 'B' bool (upper case)
  std::uint32_t size = 4;   ///< bytes per element: F 4/8, I/U 1/2/4/8, B 1
  std::uint32_t count = 1;  ///< elements
  std::uint32_t offset = 0; ///< bytes from the start of a point (fields are packed)

  std::uint64_t bytes() const { return std::uint64_t{size} * count; }
  /// "F4", "U2", "F8x3" (count shown when not 1).
  std::string type_text() const;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t point_bytes = 0;  ///< sum of the fields' bytes (PCL's point_step)
  std::uint32_t width = 0;        ///< WIDTH (POINTS when absent)
  std::uint32_t height = 0;       ///< HEIGHT (1 when absent); > 1: organized
  std::uint64_t points = 0;       ///< POINTS = WIDTH x HEIGHT
  PcdEncoding encoding = PcdEncoding::ascii;
  /// VIEWPOINT tx ty tz qw qx qy qz (identity when absent).
  std::array<double, 7> viewpoint{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  std::size_t data_offset = 0;  ///< first byte after the DATA line
  std::size_t data_line = 0;    ///< 1-based line number of that byte (for ASCII data)

  /// The first field called `name`, or nullptr.
  const PcdField* find(std::string_view name) const;
  /// "x y z intensity".
  std::string field_names() const;
  std::uint64_t cloud_bytes() const { return points * point_bytes; }
};

/// Parses and checks the header at the start of `data`: known keywords only, each
/// once, in an order PCL reads as written (FIELDS, SIZE, TYPE, COUNT before
/// POINTS, DATA last); as many SIZE/TYPE/COUNT values as fields, each a valid PCD
/// type; WIDTH x HEIGHT = POINTS; x, y, z present once each as F4 or F8 with
/// COUNT 1; sizes within `limits`. Throws PcdError naming `file` and the line.
PcdHeader parse_pcd_header(const std::uint8_t* data, std::size_t size, const std::string& file,
                           const PcdLimits& limits);

}  // namespace flisp::pcd

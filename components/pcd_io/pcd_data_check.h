// Checks the data after a PCD header against the header, before PCL reads it,
// so PCL's reader only reads inside the file and only allocates what the file
// can fill (internal).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "components/pcd_io/pcd_header.h"

namespace flisp::pcd {

/// - binary: at least POINTS x point bytes after the header (more is fine: PCL
///   1.13's writer pads binary and binary_compressed files with zeros);
/// - binary_compressed: the 8-byte prefix (compressed and uncompressed size), the
///   compressed block inside the file and not empty, the uncompressed size equal to
///   POINTS x point bytes and reachable with LZF (at most 88 times the block);
/// - ascii: one line of sum(COUNT) values per point (empty lines skipped, as PCL
///   does), each a number that fits its field's type ("nan" and "inf" for floats),
///   and nothing but blank lines after the last point.
/// Nothing is required of the data of a cloud with 0 points. Throws PcdError
/// naming `file` and the byte offset or line.
void check_pcd_data(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
                    const std::string& file);

}  // namespace flisp::pcd

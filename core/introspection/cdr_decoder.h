// Decodes classic CDR (XCDR1), what Fast DDS 2.9 / Fast CDR 1.x write for
// final and appendable structs, into a Value tree using a TypeTable parsed from
// the writer's IDL. No DDS involved: the input is the serialized payload.
//
// Wire format, as Fast CDR 1.x writes it (verified against its output):
//  - a 4-byte RTPS encapsulation header: 0x00 0x01 (CDR little endian) or
//    0x00 0x00 (CDR big endian), then two option bytes (ignored);
//  - each primitive aligned to its size (8-byte types to 8), counted from the
//    first byte after the header; structs add no alignment or header of their own;
//    a derived struct's base members come first;
//  - string: uint32 length including the NUL terminator, then the bytes (a length
//    of 0 is accepted as the empty string, a missing terminator is tolerated);
//  - wchar: 4 bytes (UTF-32); wstring: uint32 character count, then 4 bytes each;
//  - sequence: uint32 count, then the elements; arrays: the elements only;
//  - enum: uint32; boolean: one byte, 0 or 1.
// Bytes after the top-level struct are ignored (padding, or members appended by
// a newer version of an @appendable type).
//
// Hostile input is safe: every length is checked against the remaining bytes, a
// sequence count must fit (count x smallest element size <= remaining), so memory
// stays proportional to the input, and nesting is limited. Any input either
// decodes or throws DecodeError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/introspection/idl_types.h"
#include "core/introspection/value.h"

namespace flisp::introspection {

/// Bytes that do not decode as the type. what() is "<path>: <problem> at offset
/// <n>", e.g. "PointCloud.fields[2].name: string length 4294967295 exceeds
/// remaining 12 bytes at offset 88". The path starts with the unscoped struct
/// name; the offset counts from the first byte of the buffer (the header's).
class DecodeError : public std::runtime_error {
 public:
  DecodeError(const std::string& path, std::size_t offset, const std::string& problem);
  const std::string& path() const { return path_; }
  std::size_t offset() const { return offset_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::size_t offset_;
  std::string problem_;
};

struct DecodeOptions {
  /// Deepest nesting of structs, arrays and sequences decoded (the top-level
  /// struct is level 1); deeper data is a DecodeError. Bounds recursive types.
  std::size_t max_depth = 64;
};

/// Decodes `size` bytes at `data` (encapsulation header included) as one
/// sample of the struct `type_name` (fully scoped, e.g. "flisp::msg::PointCloud").
/// Throws std::invalid_argument when `types` has no such struct, DecodeError
/// when the bytes do not decode (including @mutable structs, whose
/// parameter-list encoding is not supported).
Value decode_cdr(const TypeTable& types, std::string_view type_name, const std::uint8_t* data,
                 std::size_t size, const DecodeOptions& options = {});

}  // namespace flisp::introspection

// PcdError: a PCD file that cannot be used, with where in the file and what is
// wrong, e.g. "scan.pcd:4: SIZE has 3 values, FIELDS names 4 fields (x y z t)"
// or "scan.pcd: byte 211: binary data is truncated: ...".
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace flisp::pcd {

/// Where in a PCD file something is.
struct PcdLocation {
  std::string file;       ///< path as given, or the name given to a memory buffer
  std::size_t line = 0;   ///< 1-based line (header, or ASCII data); 0: not a line
  std::int64_t byte = -1; ///< byte offset from the start of the file; -1: not known

  /// "file:line", "file: byte N", or "file".
  std::string to_string() const;
};

/// What is wrong with a PCD file; what() is "<location>: <message>".
class PcdError : public std::runtime_error {
 public:
  PcdError(PcdLocation where, const std::string& message);
  const PcdLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  PcdLocation where_;
  std::string message_;
};

}  // namespace flisp::pcd

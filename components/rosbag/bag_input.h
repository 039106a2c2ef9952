// Random-access bytes of a bag: a file read with pread (bags are often several
// GB, so nothing is read whole) or a buffer in memory (fuzzing, chunk contents).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace flisp::rosbag {

class BagInput {
 public:
  virtual ~BagInput() = default;
  virtual uint64_t size() const = 0;
  /// Copies bytes [offset, offset + count) into `out`; the caller has checked
  /// that they lie inside size(). Throws std::runtime_error on an I/O error.
  virtual void read(uint64_t offset, void* out, std::size_t count) const = 0;
  /// The bytes themselves when the input is in memory, else nullptr.
  virtual const uint8_t* memory() const { return nullptr; }
};

/// Opens a file; throws BagError when it is missing, not a regular file or unreadable.
std::unique_ptr<BagInput> open_bag_input(const std::string& path);

/// A view of `size` bytes at `data`, which must outlive the input.
std::unique_ptr<BagInput> memory_bag_input(const uint8_t* data, std::size_t size);

}  // namespace flisp::rosbag

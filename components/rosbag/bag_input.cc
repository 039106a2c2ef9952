#include "components/rosbag/bag_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "components/rosbag/bag_error.h"

namespace flisp::rosbag {

namespace {

class FileInput : public BagInput {
 public:
  FileInput(int fd, uint64_t size, std::string path) : fd_(fd), size_(size), path_(std::move(path)) {}
  ~FileInput() override { ::close(fd_); }
  FileInput(const FileInput&) = delete;
  FileInput& operator=(const FileInput&) = delete;

  uint64_t size() const override { return size_; }

  void read(uint64_t offset, void* out, std::size_t count) const override {
    auto* bytes = static_cast<char*>(out);
    while (count > 0) {
      const ssize_t got = ::pread(fd_, bytes, count, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        throw BagError({path_, static_cast<int64_t>(offset), -1, ""},
                       got == 0 ? "the file ended while being read (did it shrink?)"
                                : std::string("cannot read (") + std::strerror(errno) + ")");
      }
      bytes += got;
      offset += static_cast<uint64_t>(got);
      count -= static_cast<std::size_t>(got);
    }
  }

 private:
  int fd_;
  uint64_t size_;
  std::string path_;
};

class MemoryInput : public BagInput {
 public:
  MemoryInput(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  uint64_t size() const override { return size_; }
  void read(uint64_t offset, void* out, std::size_t count) const override {
    if (count > 0) std::memcpy(out, data_ + offset, count);
  }
  const uint8_t* memory() const override { return data_; }

 private:
  const uint8_t* data_;
  std::size_t size_;
};

}  // namespace

std::unique_ptr<BagInput> open_bag_input(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw BagError({path, -1, -1, ""}, std::string("cannot open the bag (") + std::strerror(errno) + ")");
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw BagError({path, -1, -1, ""}, S_ISDIR(info.st_mode) ? "is a directory, not a bag"
                                                         : "is not a regular file");
  }
  return std::make_unique<FileInput>(fd, static_cast<uint64_t>(info.st_size), path);
}

std::unique_ptr<BagInput> memory_bag_input(const uint8_t* data, std::size_t size) {
  return std::make_unique<MemoryInput>(data, size);
}

}  // namespace flisp::rosbag

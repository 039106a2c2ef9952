#include "components/pcd_io/pcd_frame.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "components/pcd_io/pcd_data_check.h"
#include "components/pcd_io/pcd_pcl_reader.h"

namespace flisp::pcd {

bool PcdFrame::xyz_was_double() const {
  const PcdField* x = header.find("x");
  return x != nullptr && x->size == 8;
}

std::size_t PcdFrame::finite_points() const {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    if (std::isfinite(xyz[i]) && std::isfinite(xyz[i + 1]) && std::isfinite(xyz[i + 2])) ++count;
  }
  return count;
}

ugv::CloudView PcdFrame::view() const {
  constexpr std::size_t kPointBytes = 3 * sizeof(float);
  return ugv::CloudView::interleaved(xyz.data(), kPointBytes, kPointBytes * cols, 0,
                                     sizeof(float), 2 * sizeof(float), rows, cols, organized);
}

PcdFrame load_pcd_buffer(const void* data, std::size_t size, const std::string& name,
                         const PcdLimits& limits) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  if (size > limits.max_file_bytes) {
    throw PcdError({name, 0, -1}, "the file has " + std::to_string(size) +
                                      " bytes, more than the limit of " +
                                      std::to_string(limits.max_file_bytes));
  }
  PcdFrame frame;
  frame.header = parse_pcd_header(bytes, size, name, limits);
  check_pcd_data(frame.header, bytes, size, name);
  frame.rows = frame.header.height;
  frame.cols = frame.header.width;
  frame.organized = frame.header.height > 1;
  if (frame.header.points > 0) read_points_with_pcl(frame.header, bytes, size, name, frame);
  return frame;
}

namespace {

[[noreturn]] void cannot_read(const std::string& path, const char* what, int error) {
  throw PcdError({path, 0, -1}, std::string(what) + " (" + std::strerror(error) + ")");
}

std::vector<std::uint8_t> read_whole_file(const std::string& path, const PcdLimits& limits) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) cannot_read(path, "cannot read the PCD file", errno);
  if (S_ISDIR(info.st_mode)) {
    throw PcdError({path, 0, -1}, "is a directory, not a PCD file");
  }
  if (!S_ISREG(info.st_mode)) {
    throw PcdError({path, 0, -1}, "is not a regular file (a device, pipe or socket), not a PCD file");
  }
  if (static_cast<std::uint64_t>(info.st_size) > limits.max_file_bytes) {
    throw PcdError({path, 0, -1}, "the file has " + std::to_string(info.st_size) +
                                      " bytes, more than the limit of " +
                                      std::to_string(limits.max_file_bytes));
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) cannot_read(path, "cannot open the PCD file", errno);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(info.st_size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      cannot_read(path, "cannot read the PCD file", error);
    }
    if (got == 0) break;  // shrank while being read
    done += static_cast<std::size_t>(got);
  }
  ::close(fd);
  bytes.resize(done);
  return bytes;
}

}  // namespace

PcdFrame load_pcd_file(const std::string& path, const PcdLimits& limits) {
  if (path.empty()) throw PcdError({"''", 0, -1}, "no PCD file name given");
  const std::vector<std::uint8_t> bytes = read_whole_file(path, limits);
  return load_pcd_buffer(bytes.data(), bytes.size(), path, limits);
}

}  // namespace flisp::pcd

#include "components/pcd_io/pcd_pcl_reader.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <istream>
#include <limits>
#include <streambuf>

namespace flisp::pcd {

namespace {

// A read-only stream over bytes in memory (PCL's readers take std::istream).
class MemoryBuffer : public std::streambuf {
 public:
  MemoryBuffer(const std::uint8_t* data, std::size_t size) {
    char* begin = const_cast<char*>(reinterpret_cast<const char*>(data));
    setg(begin, begin, begin + size);
  }

 protected:
  pos_type seekoff(off_type offset, std::ios_base::seekdir dir,
                   std::ios_base::openmode /*which*/) override {
    const off_type base = dir == std::ios_base::beg   ? 0
                          : dir == std::ios_base::cur ? gptr() - eback()
                                                      : egptr() - eback();
    return seekpos(pos_type(base + offset), std::ios_base::in);
  }
  pos_type seekpos(pos_type position, std::ios_base::openmode /*which*/) override {
    const off_type offset = position;
    if (offset < 0 || offset > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + offset, egptr());
    return position;
  }
};

// PCL prints warnings ("no HEIGHT given ...") and errors to stderr; every failure
// here becomes a PcdError that says more, so PCL is silenced while it reads.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

[[noreturn]] void pcl_failed(const std::string& file, const std::string& what) {
  throw PcdError({file, 0, -1}, "PCL's reader " + what);
}

int expected_datatype(const PcdField& field) {
  switch (field.type) {
    case 'F': return field.size == 4 ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::FLOAT64;
    case 'B': return pcl::PCLPointField::BOOL;
    case 'I':
      return field.size == 1   ? pcl::PCLPointField::INT8
             : field.size == 2 ? pcl::PCLPointField::INT16
             : field.size == 4 ? pcl::PCLPointField::INT32
                               : pcl::PCLPointField::INT64;
    default:
      return field.size == 1   ? pcl::PCLPointField::UINT8
             : field.size == 2 ? pcl::PCLPointField::UINT16
             : field.size == 4 ? pcl::PCLPointField::UINT32
                               : pcl::PCLPointField::UINT64;
  }
}

// What PCL made of the header must be what was checked, or the body checks do
// not hold for what PCL reads.
void check_same_layout(const PcdHeader& header, const pcl::PCLPointCloud2& cloud,
                       const std::string& file) {
  bool same = cloud.width == header.width && cloud.height == header.height &&
              cloud.point_step == header.point_bytes && cloud.data.size() == header.cloud_bytes() &&
              cloud.fields.size() == header.fields.size();
  for (std::size_t i = 0; same && i < cloud.fields.size(); ++i) {
    const pcl::PCLPointField& got = cloud.fields[i];
    const PcdField& want = header.fields[i];
    same = got.name == want.name && got.offset == want.offset && got.count == want.count &&
           got.datatype == expected_datatype(want);
  }
  if (!same) pcl_failed(file, "read the header differently from the check before it");
}

// The largest double that still rounds to a finite float.
constexpr double kFloatLimit = 0x1.ffffffp127;

float to_float(double value) {
  if (std::isnan(value)) return std::numeric_limits<float>::quiet_NaN();
  if (value >= kFloatLimit) return std::numeric_limits<float>::infinity();
  if (value <= -kFloatLimit) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(value);
}

template <class T>
float read_as_float(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  if constexpr (std::is_same_v<T, double>) {
    return to_float(value);
  } else {
    return static_cast<float>(value);
  }
}

float read_value(const std::uint8_t* at, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::FLOAT32: return read_as_float<float>(at);
    case pcl::PCLPointField::FLOAT64: return read_as_float<double>(at);
    case pcl::PCLPointField::INT8: return read_as_float<std::int8_t>(at);
    case pcl::PCLPointField::UINT8: return read_as_float<std::uint8_t>(at);
    case pcl::PCLPointField::INT16: return read_as_float<std::int16_t>(at);
    case pcl::PCLPointField::UINT16: return read_as_float<std::uint16_t>(at);
    case pcl::PCLPointField::INT32: return read_as_float<std::int32_t>(at);
    case pcl::PCLPointField::UINT32: return read_as_float<std::uint32_t>(at);
    case pcl::PCLPointField::INT64: return read_as_float<std::int64_t>(at);
    case pcl::PCLPointField::UINT64: return read_as_float<std::uint64_t>(at);
    case pcl::PCLPointField::BOOL: return *at != 0 ? 1.0f : 0.0f;
    default: return std::numeric_limits<float>::quiet_NaN();
  }
}

const pcl::PCLPointField* find_field(const pcl::PCLPointCloud2& cloud, const char* name) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

void extract(const pcl::PCLPointCloud2& cloud, PcdFrame& frame) {
  const pcl::PCLPointField* fields[3] = {find_field(cloud, "x"), find_field(cloud, "y"),
                                         find_field(cloud, "z")};
  const pcl::PCLPointField* intensity = find_field(cloud, "intensity");
  const std::size_t points = frame.size();
  frame.xyz.resize(points * 3);
  if (intensity != nullptr) frame.intensity.resize(points);
  const std::uint8_t* data = cloud.data.data();
  for (std::size_t i = 0; i < points; ++i) {
    const std::uint8_t* point = data + i * cloud.point_step;
    for (int axis = 0; axis < 3; ++axis) {
      frame.xyz[i * 3 + axis] = read_value(point + fields[axis]->offset, fields[axis]->datatype);
    }
    if (intensity != nullptr) {
      frame.intensity[i] = read_value(point + intensity->offset, intensity->datatype);
    }
  }
}

}  // namespace

void read_points_with_pcl(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
                          const std::string& file, PcdFrame& frame) {
  const QuietPcl quiet;
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 cloud;
  try {
    // Only the header's bytes: PCL's header loop reads on past DATA otherwise.
    MemoryBuffer header_bytes(data, header.data_offset);
    std::istream header_stream(&header_bytes);
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    int data_type = 0;
    unsigned int data_index = 0;
    if (reader.readHeader(header_stream, cloud, origin, orientation, version, data_type,
                          data_index) != 0) {
      pcl_failed(file, "refused the header");
    }
    const int expected_type = header.encoding == PcdEncoding::ascii    ? 0
                              : header.encoding == PcdEncoding::binary ? 1
                                                                       : 2;
    if (data_type != expected_type) {
      pcl_failed(file, "read another DATA encoding than the header's");
    }
    check_same_layout(header, cloud, file);
    int result = 0;
    if (header.encoding == PcdEncoding::ascii) {
      MemoryBuffer body(data + header.data_offset, size - header.data_offset);
      std::istream body_stream(&body);
      result = reader.readBodyASCII(body_stream, cloud, version);
    } else {
      result = reader.readBodyBinary(data + header.data_offset, cloud, version,
                                     header.encoding == PcdEncoding::binary_compressed, 0);
    }
    if (result != 0 && header.encoding == PcdEncoding::binary_compressed) {
      // The one thing not checked before: whether the LZF stream itself is sound
      // (PCL's decompressor is bounds-checked; it stops and says so).
      throw PcdError({file, 0, static_cast<std::int64_t>(header.data_offset + 8)},
                     "the binary_compressed block is corrupt: its LZF data does not "
                     "decompress to the " + std::to_string(header.cloud_bytes()) +
                         " bytes it declares");
    }
    if (result != 0) {
      pcl_failed(file, std::string("could not read the ") + to_string(header.encoding) + " data");
    }
    check_same_layout(header, cloud, file);
  } catch (const PcdError&) {
    throw;
  } catch (const std::exception& error) {
    pcl_failed(file, std::string("failed: ") + error.what());
  }
  extract(cloud, frame);
}

}  // namespace flisp::pcd

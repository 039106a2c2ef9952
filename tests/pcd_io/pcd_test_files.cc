#include "tests/pcd_io/pcd_test_files.h"

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flisp::pcd::test {

pcl::PCLPointCloud2 make_cloud(const std::vector<FieldSpec>& fields, std::uint32_t width,
                               std::uint32_t height) {
  pcl::PCLPointCloud2 cloud;
  std::uint32_t offset = 0;
  for (const FieldSpec& spec : fields) {
    pcl::PCLPointField field;
    field.name = spec.name;
    field.offset = offset;
    field.datatype = spec.datatype;
    field.count = spec.count;
    offset += static_cast<std::uint32_t>(pcl::getFieldSize(spec.datatype)) * spec.count;
    cloud.fields.push_back(field);
  }
  cloud.width = width;
  cloud.height = height;
  cloud.point_step = offset;
  cloud.row_step = offset * width;
  cloud.is_dense = false;
  cloud.data.assign(static_cast<std::size_t>(cloud.row_step) * height, 0);
  return cloud;
}

pcl::PCLPointCloud2 xyzi_cloud(const std::vector<float>& xyzi, std::uint32_t rows,
                               std::uint32_t cols) {
  pcl::PCLPointCloud2 cloud = make_cloud({{"x"}, {"y"}, {"z"}, {"intensity"}}, cols, rows);
  if (xyzi.size() * sizeof(float) != cloud.data.size()) {
    throw std::invalid_argument("xyzi_cloud: size mismatch");
  }
  std::memcpy(cloud.data.data(), xyzi.data(), cloud.data.size());
  return cloud;
}

void write_with_pcl(const std::string& path, const pcl::PCLPointCloud2& cloud,
                    PcdEncoding encoding, int precision) {
  pcl::PCDWriter writer;
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int result = -1;
  switch (encoding) {
    case PcdEncoding::ascii:
      result = writer.writeASCII(path, cloud, origin, orientation, precision);
      break;
    case PcdEncoding::binary: result = writer.writeBinary(path, cloud, origin, orientation); break;
    case PcdEncoding::binary_compressed:
      result = writer.writeBinaryCompressed(path, cloud, origin, orientation);
      break;
  }
  if (result != 0) throw std::runtime_error("PCL could not write " + path);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::size_t data_offset(const std::string& pcd) {
  const std::size_t data = pcd.find("\nDATA ");
  if (data == std::string::npos) throw std::invalid_argument("no DATA line");
  return pcd.find('\n', data + 1) + 1;
}

std::size_t compressed_block_end(const std::string& pcd) {
  const std::size_t data = data_offset(pcd);
  std::uint32_t compressed = 0;
  std::memcpy(&compressed, pcd.data() + data, 4);
  return data + 8 + compressed;
}

std::string replace_header_line(const std::string& pcd, const std::string& keyword,
                                const std::string& line) {
  const std::size_t header_end = data_offset(pcd);
  std::size_t start = 0;
  while (start < header_end) {
    const std::size_t end = pcd.find('\n', start);
    if (pcd.compare(start, keyword.size() + 1, keyword + " ") == 0) {
      return pcd.substr(0, start) + (line.empty() ? "" : line + "\n") + pcd.substr(end + 1);
    }
    start = end + 1;
  }
  throw std::invalid_argument("no header line " + keyword);
}

}  // namespace flisp::pcd::test

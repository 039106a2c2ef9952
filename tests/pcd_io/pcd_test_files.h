// Test support: PCD files written by PCL's own writer (the independent
// implementation), and byte edits that break them in known ways.
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "components/pcd_io/pcd_header.h"

namespace flisp::pcd::test {

/// A field of a cloud built by make_cloud(): a pcl::PCLPointField datatype.
struct FieldSpec {
  std::string name;
  std::uint8_t datatype = pcl::PCLPointField::FLOAT32;
  std::uint32_t count = 1;
};

/// A zeroed cloud of width x height points with these fields, packed in order.
pcl::PCLPointCloud2 make_cloud(const std::vector<FieldSpec>& fields, std::uint32_t width,
                               std::uint32_t height);

/// Sets element 0 of field `name` of point `index` (row-major) to `value`.
template <class T>
void set_value(pcl::PCLPointCloud2& cloud, std::size_t index, const std::string& name, T value) {
  for (const auto& field : cloud.fields) {
    if (field.name != name) continue;
    std::memcpy(&cloud.data[index * cloud.point_step + field.offset], &value, sizeof value);
    return;
  }
  throw std::invalid_argument("no field " + name);
}

/// x, y, z, intensity float32 from rows x cols x 4 floats (tunnel_scan.h's layout).
pcl::PCLPointCloud2 xyzi_cloud(const std::vector<float>& xyzi, std::uint32_t rows,
                               std::uint32_t cols);

/// Writes `cloud` with pcl::PCDWriter in `encoding` (ASCII with `precision`
/// significant digits); throws std::runtime_error when PCL fails.
void write_with_pcl(const std::string& path, const pcl::PCLPointCloud2& cloud,
                    PcdEncoding encoding, int precision = 8);

std::string read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::string& bytes);

/// Byte offset of the data: just after the DATA line.
std::size_t data_offset(const std::string& pcd);

/// Where a binary_compressed block ends (after its 8-byte prefix and compressed
/// bytes). PCL 1.13 pads binary and binary_compressed files with zeros (to a page
/// multiple, or by a page), so the file's end is not the data's.
std::size_t compressed_block_end(const std::string& pcd);

/// `pcd` with its header line starting with `keyword` (e.g. "POINTS") replaced by
/// `line` (no newline); "" removes the line. Throws when there is no such line.
std::string replace_header_line(const std::string& pcd, const std::string& keyword,
                                const std::string& line);

}  // namespace flisp::pcd::test

// Writes the PCD fuzz seed corpus (tests/fuzz/corpus/pcd/): small valid files
// written by PCL's own writer from tunnel_scan.h's scans in every encoding and
// layout, and broken ones, each a few KB. Prints how far each gets through the
// fuzz target's path. Not built by default:
//   cmake --build build --target make_pcd_corpus && build/tests/fuzz/make_pcd_corpus DIR
#include <pcl/PCLPointCloud2.h>

#include <cstring>
#include <iostream>
#include <string>

#include "components/pcd_io/pcd_frame.h"
#include "components/ugv_planner/ugv_planner.h"
#include "tests/fuzz/pcd_fuzz.h"
#include "tests/pcd_io/pcd_test_files.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace {

namespace pt = flisp::pcd::test;
using flisp::pcd::PcdEncoding;
using flisp::ugv::test::TunnelScan;
using flisp::ugv::test::TunnelScanSpec;

std::string g_dir;

// x y z float32 (and intensity when asked) of a scan.
pcl::PCLPointCloud2 cloud_of(const TunnelScan& scan, bool intensity) {
  if (intensity) {
    return pt::xyzi_cloud(scan.xyzi, static_cast<std::uint32_t>(scan.rows),
                          static_cast<std::uint32_t>(scan.cols));
  }
  pcl::PCLPointCloud2 cloud = pt::make_cloud({{"x"}, {"y"}, {"z"}},
                                             static_cast<std::uint32_t>(scan.cols),
                                             static_cast<std::uint32_t>(scan.rows));
  for (std::size_t i = 0; i < scan.rows * scan.cols; ++i) {
    pt::set_value(cloud, i, "x", scan.xyzi[4 * i]);
    pt::set_value(cloud, i, "y", scan.xyzi[4 * i + 1]);
    pt::set_value(cloud, i, "z", scan.xyzi[4 * i + 2]);
  }
  return cloud;
}

void report(const std::string& name) {
  const std::string bytes = pt::read_bytes(g_dir + "/" + name);
  std::cout << name << " (" << bytes.size() << " bytes): ";
  try {
    const flisp::pcd::PcdFrame frame = flisp::pcd::load_pcd_buffer(bytes.data(), bytes.size(), name);
    const flisp::ugv::UgvPlan plan = flisp::ugv::plan(frame.view(), {0.0, 0.0, 9.81},
                                                      flisp::fuzz::pcd_fuzz_planner_params());
    std::cout << to_string(plan.status) << ": " << plan.reason << "\n";
  } catch (const flisp::pcd::PcdError& error) {
    std::cout << "rejected: " << error.message() << "\n";
  }
}

// PCL pads binary files with zeros; the corpus keeps only the data.
std::string trimmed(const std::string& bytes, std::size_t data_bytes, PcdEncoding encoding) {
  const std::size_t data = pt::data_offset(bytes);
  if (encoding == PcdEncoding::binary) return bytes.substr(0, data + data_bytes);
  if (encoding == PcdEncoding::binary_compressed) {
    return bytes.substr(0, pt::compressed_block_end(bytes));
  }
  return bytes;
}

void write(const std::string& name, const pcl::PCLPointCloud2& cloud, PcdEncoding encoding,
           int precision = 6) {
  const std::string path = g_dir + "/" + name;
  pt::write_with_pcl(path, cloud, encoding, precision);
  pt::write_bytes(path, trimmed(pt::read_bytes(path), cloud.data.size(), encoding));
  report(name);
}

void write_bytes(const std::string& name, const std::string& bytes) {
  pt::write_bytes(g_dir + "/" + name, bytes);
  report(name);
}

TunnelScanSpec small_spec(std::size_t rows, std::size_t cols) {
  TunnelScanSpec spec;
  spec.rows = rows;
  spec.cols = cols;
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_pcd_corpus DIR\n";
    return 2;
  }
  g_dir = argv[1];
  // 16 x 128 is about the smallest scan that plans (degraded: few floor stations).
  const TunnelScan tunnel = make_tunnel_scan(small_spec(16, 128));
  write("tunnel_16x128_binary.pcd", cloud_of(tunnel, false), PcdEncoding::binary);
  write("tunnel_16x128_compressed.pcd", cloud_of(tunnel, true), PcdEncoding::binary_compressed);
  const TunnelScan organized = make_tunnel_scan(small_spec(16, 64));
  write("tunnel_16x64_binary.pcd", cloud_of(organized, false), PcdEncoding::binary);
  TunnelScanSpec curve = small_spec(8, 64);
  curve.curve_radius_m = 60.0;
  curve.curve_start_x_m = 10.0;
  curve.people.push_back({});
  write("curve_person_8x64_ascii.pcd", cloud_of(make_tunnel_scan(curve), false), PcdEncoding::ascii);
  write("unorganized_binary.pcd", cloud_of(unorganized(organized, 1), false), PcdEncoding::binary);

  // float64 x y z around an unsigned ring field, unorganized.
  const TunnelScan sparse = unorganized(make_tunnel_scan(small_spec(8, 32)), 2);
  pcl::PCLPointCloud2 f64 = pt::make_cloud({{"ring", pcl::PCLPointField::UINT16},
                                            {"x", pcl::PCLPointField::FLOAT64},
                                            {"y", pcl::PCLPointField::FLOAT64},
                                            {"z", pcl::PCLPointField::FLOAT64}},
                                           static_cast<std::uint32_t>(sparse.cols), 1);
  for (std::size_t i = 0; i < sparse.cols; ++i) {
    pt::set_value(f64, i, "ring", static_cast<std::uint16_t>(i % 8));
    pt::set_value(f64, i, "x", static_cast<double>(sparse.xyzi[4 * i]));
    pt::set_value(f64, i, "y", static_cast<double>(sparse.xyzi[4 * i + 1]));
    pt::set_value(f64, i, "z", static_cast<double>(sparse.xyzi[4 * i + 2]));
  }
  write("float64_ring_binary.pcd", f64, PcdEncoding::binary);
  write("float64_ring_compressed.pcd", f64, PcdEncoding::binary_compressed);
  write("float64_ring_ascii.pcd", f64, PcdEncoding::ascii, 9);

  // An Ouster-like point: t, x, y, z, reflectivity, ring, ambient, range, normal[3].
  const TunnelScan ouster = make_tunnel_scan(small_spec(4, 32));
  pcl::PCLPointCloud2 os = pt::make_cloud(
      {{"t", pcl::PCLPointField::UINT32}, {"x"}, {"y"}, {"z"},
       {"reflectivity", pcl::PCLPointField::UINT16}, {"ring", pcl::PCLPointField::UINT8},
       {"ambient", pcl::PCLPointField::INT16}, {"range", pcl::PCLPointField::UINT32},
       {"normal", pcl::PCLPointField::FLOAT32, 3}},
      32, 4);
  for (std::size_t i = 0; i < 128; ++i) {
    pt::set_value(os, i, "t", static_cast<std::uint32_t>(i * 781));
    pt::set_value(os, i, "x", ouster.xyzi[4 * i]);
    pt::set_value(os, i, "y", ouster.xyzi[4 * i + 1]);
    pt::set_value(os, i, "z", ouster.xyzi[4 * i + 2]);
    pt::set_value(os, i, "ring", static_cast<std::uint8_t>(i / 32));
  }
  write("ouster_like_compressed.pcd", os, PcdEncoding::binary_compressed);
  write("ouster_like_ascii.pcd", os, PcdEncoding::ascii);

  write_bytes("v5_header_ascii.pcd",
              "# .PCD v.5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\nDATA ascii\n"
              "1 0 0\nnan nan nan\n2.5 -1e-3 inf\n");
  write_bytes("empty.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                           "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA binary\n");

  // Broken files, one problem each.
  const std::string binary = pt::read_bytes(g_dir + "/tunnel_16x64_binary.pcd");
  const std::string compressed = pt::read_bytes(g_dir + "/ouster_like_compressed.pcd");
  write_bytes("broken_truncated_binary.pcd", binary.substr(0, binary.size() / 3));
  write_bytes("broken_truncated_compressed.pcd", compressed.substr(0, compressed.size() / 3));
  write_bytes("broken_points_lie.pcd", pt::replace_header_line(binary, "POINTS", "POINTS 1025"));
  write_bytes("broken_type_count.pcd", pt::replace_header_line(binary, "TYPE", "TYPE F F"));
  write_bytes("broken_size_count.pcd", pt::replace_header_line(binary, "SIZE", "SIZE 4 4"));
  write_bytes("broken_no_x.pcd", pt::replace_header_line(binary, "FIELDS", "FIELDS a y z"));
  std::string lzf = compressed;
  const std::uint32_t lie = 0x40000;
  std::memcpy(&lzf[pt::data_offset(lzf) + 4], &lie, 4);
  write_bytes("broken_compressed_size.pcd", lzf);
  return 0;
}

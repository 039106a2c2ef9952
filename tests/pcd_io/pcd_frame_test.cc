// PCD files written by PCL's own writer, in every encoding, organized or not,
// with extra fields and float64 coordinates: the loaded points are the written
// ones, bit for bit (NaN where NaN was written).
#include "components/pcd_io/pcd_frame.h"

#include <pcl/PCLPointCloud2.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "tests/pcd_io/pcd_test_files.h"
#include "tests/support/child_process.h"

namespace flisp::pcd {
namespace {

using test::FieldSpec;
using test::make_cloud;
using test::set_value;

constexpr PcdEncoding kEncodings[] = {PcdEncoding::ascii, PcdEncoding::binary,
                                      PcdEncoding::binary_compressed};
const float kNaN = std::numeric_limits<float>::quiet_NaN();

std::uint32_t bits(float value) {
  std::uint32_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

// Equal bit for bit, except that any NaN matches any NaN (PCL writes "nan" in ASCII).
bool same_float(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || bits(a) == bits(b);
}

struct Expected {
  std::vector<float> xyz;
};

// Random float32 coordinates (exact in ASCII at 9 significant digits), every 7th point NaN.
Expected fill_random_xyz(pcl::PCLPointCloud2& cloud, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-80.0f, 80.0f);
  Expected expected;
  const std::size_t points = std::size_t{cloud.width} * cloud.height;
  for (std::size_t i = 0; i < points; ++i) {
    const bool nan = i % 7 == 3;
    for (const char* axis : {"x", "y", "z"}) {
      const float value = nan ? kNaN : coordinate(rng);
      set_value(cloud, i, axis, value);
      expected.xyz.push_back(value);
    }
  }
  return expected;
}

void check_points(const PcdFrame& frame, const std::vector<float>& expected) {
  REQUIRE(frame.xyz.size() == expected.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (!same_float(frame.xyz[i], expected[i])) {
      if (++mismatches < 5) {
        UNSCOPED_INFO("value " << i << ": got " << frame.xyz[i] << ", wrote " << expected[i]);
      }
    }
  }
  CHECK(mismatches == 0);
}

std::string temp_path(const std::string& name) {
  static const std::string dir = flisp::test::make_temp_dir("flisp-pcd-frame");
  return dir + "/" + name;
}

TEST_CASE("xyz + intensity in every encoding, organized and not", "[pcd]") {
  for (const PcdEncoding encoding : kEncodings) {
    for (const std::uint32_t height : {1u, 4u}) {
      INFO(to_string(encoding) << ", height " << height);
      pcl::PCLPointCloud2 cloud = make_cloud({{"x"}, {"y"}, {"z"}, {"intensity"}}, 10, height);
      const Expected expected = fill_random_xyz(cloud, height);
      for (std::size_t i = 0; i < 10u * height; ++i) {
        set_value(cloud, i, "intensity", static_cast<float>(i));
      }
      const std::string path = temp_path("xyzi.pcd");
      test::write_with_pcl(path, cloud, encoding, 9);
      const PcdFrame frame = load_pcd_file(path);
      CHECK(frame.header.encoding == encoding);
      CHECK(frame.rows == height);
      CHECK(frame.cols == 10);
      CHECK(frame.organized == (height > 1));
      CHECK_FALSE(frame.xyz_was_double());
      check_points(frame, expected.xyz);
      REQUIRE(frame.intensity.size() == 10u * height);
      CHECK(frame.intensity.back() == static_cast<float>(10 * height - 1));
      CHECK(frame.finite_points() == 10u * height - (10u * height + 3) / 7);
    }
  }
}

TEST_CASE("PCL's default ASCII precision (8 digits) on values it prints exactly", "[pcd]") {
  pcl::PCLPointCloud2 cloud = make_cloud({{"x"}, {"y"}, {"z"}}, 64, 1);
  std::vector<float> expected;
  for (std::size_t i = 0; i < 64; ++i) {
    for (const char* axis : {"x", "y", "z"}) {
      const float value = static_cast<float>(static_cast<int>(i) - 20) * 0.125f + (axis[0] - 'x');
      set_value(cloud, i, axis, value);
      expected.push_back(value);
    }
  }
  const std::string path = temp_path("ascii8.pcd");
  test::write_with_pcl(path, cloud, PcdEncoding::ascii);
  check_points(load_pcd_file(path), expected);
}

TEST_CASE("an Ouster-like layout: extra fields of every type around x, y, z", "[pcd]") {
  const std::vector<FieldSpec> fields = {
      {"t", pcl::PCLPointField::UINT32},       {"x"},
      {"y"},                                   {"z"},
      {"reflectivity", pcl::PCLPointField::UINT16},
      {"ring", pcl::PCLPointField::UINT8},     {"ambient", pcl::PCLPointField::INT16},
      {"range", pcl::PCLPointField::UINT32},   {"normal", pcl::PCLPointField::FLOAT32, 3},
      {"intensity", pcl::PCLPointField::UINT16}, {"stamp", pcl::PCLPointField::FLOAT64}};
  for (const PcdEncoding encoding : kEncodings) {
    INFO(to_string(encoding));
    pcl::PCLPointCloud2 cloud = make_cloud(fields, 16, 8);
    const Expected expected = fill_random_xyz(cloud, 7);
    for (std::size_t i = 0; i < 128; ++i) {
      set_value(cloud, i, "t", static_cast<std::uint32_t>(i * 1000));
      set_value(cloud, i, "ring", static_cast<std::uint8_t>(i / 16));
      set_value(cloud, i, "intensity", static_cast<std::uint16_t>(60000 - i));
      set_value(cloud, i, "stamp", 1.0e9 + static_cast<double>(i));
    }
    const std::string path = temp_path("ouster.pcd");
    test::write_with_pcl(path, cloud, encoding, 9);
    const PcdFrame frame = load_pcd_file(path);
    CHECK(frame.header.field_names() ==
          "t x y z reflectivity ring ambient range normal intensity stamp");
    CHECK(frame.organized);
    check_points(frame, expected.xyz);
    REQUIRE(frame.intensity.size() == 128);
    CHECK(frame.intensity[5] == 59995.0f);
  }
}

TEST_CASE("float64 x, y, z are converted to float", "[pcd]") {
  const double big = 1.0e300;
  for (const PcdEncoding encoding : kEncodings) {
    INFO(to_string(encoding));
    pcl::PCLPointCloud2 cloud = make_cloud({{"x", pcl::PCLPointField::FLOAT64},
                                            {"y", pcl::PCLPointField::FLOAT64},
                                            {"z", pcl::PCLPointField::FLOAT64}},
                                           50, 1);
    std::vector<float> expected;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
    for (std::size_t i = 0; i < 50; ++i) {
      for (const char* axis : {"x", "y", "z"}) {
        // ASCII keeps 17 digits, enough for any double.
        double value = coordinate(rng);
        if (i == 10) value = std::numeric_limits<double>::quiet_NaN();
        if (i == 11) value = axis[0] == 'x' ? big : -big;  // beyond float: infinite
        set_value(cloud, i, axis, value);
        expected.push_back(i == 11 ? (axis[0] == 'x' ? 1.0f : -1.0f) *
                                         std::numeric_limits<float>::infinity()
                                   : static_cast<float>(value));
      }
    }
    const std::string path = temp_path("double.pcd");
    test::write_with_pcl(path, cloud, encoding, 17);
    const PcdFrame frame = load_pcd_file(path);
    CHECK(frame.xyz_was_double());
    check_points(frame, expected);
  }
}

TEST_CASE("the view reads the frame in place", "[pcd]") {
  pcl::PCLPointCloud2 cloud = make_cloud({{"x"}, {"y"}, {"z"}}, 5, 3);
  const Expected expected = fill_random_xyz(cloud, 11);
  const std::string path = temp_path("view.pcd");
  test::write_with_pcl(path, cloud, PcdEncoding::binary);
  const PcdFrame frame = load_pcd_file(path);
  const ugv::CloudView view = frame.view();
  CHECK(view.check().empty());
  CHECK(view.rows == 3);
  CHECK(view.cols == 5);
  CHECK(view.organized);
  const Eigen::Vector3f p = view.at(2, 4);
  CHECK(same_float(p.x(), expected.xyz[14 * 3]));
  CHECK(same_float(p.y(), expected.xyz[14 * 3 + 1]));
  CHECK(same_float(p.z(), expected.xyz[14 * 3 + 2]));
}

TEST_CASE("a buffer loads like the file", "[pcd]") {
  pcl::PCLPointCloud2 cloud = make_cloud({{"x"}, {"y"}, {"z"}}, 20, 1);
  const Expected expected = fill_random_xyz(cloud, 5);
  const std::string path = temp_path("buffer.pcd");
  test::write_with_pcl(path, cloud, PcdEncoding::binary_compressed);
  const std::string bytes = test::read_bytes(path);
  const PcdFrame frame = load_pcd_buffer(bytes.data(), bytes.size(), "memory.pcd");
  check_points(frame, expected.xyz);
}

TEST_CASE("VIEWPOINT is read, not applied", "[pcd]") {
  const std::string pcd =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
      "VIEWPOINT 1 2 3 0 0 0 1\nPOINTS 1\nDATA ascii\n4 5 6\n";
  const PcdFrame frame = load_pcd_buffer(pcd.data(), pcd.size(), "vp.pcd");
  CHECK(frame.header.viewpoint[0] == 1.0);
  CHECK(frame.header.viewpoint[6] == 1.0);
  CHECK(frame.xyz == std::vector<float>{4.0f, 5.0f, 6.0f});
}

TEST_CASE("old headers: no WIDTH/HEIGHT (v0.5), no COUNT, CRLF lines, comments", "[pcd]") {
  const std::string pcd =
      "# .PCD v.5\r\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE f f f\r\n# comment\r\nPOINTS 2\r\n"
      "DATA ascii\r\n1 2 3\r\n\n4 5 6\r\n\r\n";
  const PcdFrame frame = load_pcd_buffer(pcd.data(), pcd.size(), "old.pcd");
  CHECK(frame.rows == 1);
  CHECK(frame.cols == 2);
  CHECK(frame.xyz == std::vector<float>{1, 2, 3, 4, 5, 6});
}

TEST_CASE("binary data that reads like header lines is data", "[pcd]") {
  // PCL's header loop reads on past DATA; only the header's bytes are handed to it.
  const std::string data = "#\nPOINTS 999999999\nFIELDS a\n";
  const std::string pcd = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\n"
                          "POINTS 3\nDATA binary\n" + data + std::string(36 - data.size(), '\0');
  const PcdFrame frame = load_pcd_buffer(pcd.data(), pcd.size(), "tricky.pcd");
  REQUIRE(frame.size() == 3);
  float first;
  std::memcpy(&first, data.data(), sizeof first);
  CHECK(same_float(frame.xyz[0], first));
}

TEST_CASE("a file of 0 points loads as an empty frame", "[pcd]") {
  for (const char* data : {"ascii", "binary", "binary_compressed"}) {
    const std::string pcd = std::string("VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                        "COUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ") +
                            data + "\n";
    const PcdFrame frame = load_pcd_buffer(pcd.data(), pcd.size(), "empty.pcd");
    CHECK(frame.empty());
    CHECK(frame.xyz.empty());
    CHECK(frame.view().empty());
  }
}

}  // namespace
}  // namespace flisp::pcd

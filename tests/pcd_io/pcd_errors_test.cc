// Bad PCD files: each is a PcdError naming the file, the line or byte, and what
// is wrong, before PCL reads past the file or allocates what the header claims.
#include <pcl/PCLPointCloud2.h>

#include <cstdint>
#include <cstring>
#include <string>

#include <catch2/catch.hpp>

#include "components/pcd_io/pcd_frame.h"
#include "tests/pcd_io/pcd_test_files.h"
#include "tests/support/child_process.h"

namespace flisp::pcd {
namespace {

using Catch::Contains;

const std::string& dir() {
  static const std::string path = flisp::test::make_temp_dir("flisp-pcd-errors");
  return path;
}

// A valid 8 x 4 cloud of x y z intensity as PCL writes it in `encoding`.
std::string valid_file(PcdEncoding encoding) {
  pcl::PCLPointCloud2 cloud = test::make_cloud({{"x"}, {"y"}, {"z"}, {"intensity"}}, 8, 4);
  for (std::size_t i = 0; i < 32; ++i) {
    test::set_value(cloud, i, "x", 1.5f * static_cast<float>(i));
    test::set_value(cloud, i, "y", -0.25f * static_cast<float>(i));
  }
  const std::string path = dir() + "/valid.pcd";
  test::write_with_pcl(path, cloud, encoding);
  return test::read_bytes(path);
}

// The PcdError of loading `bytes` (written to a file); fails when it loads.
PcdError error_of(const std::string& bytes, const PcdLimits& limits = {}) {
  const std::string path = dir() + "/bad.pcd";
  test::write_bytes(path, bytes);
  try {
    load_pcd_file(path, limits);
  } catch (const PcdError& error) {
    INFO(error.what());
    CHECK(error.where().file == path);
    return error;
  }
  FAIL("loaded: " << bytes.substr(0, 200));
  throw std::logic_error("unreachable");
}

std::string header(const std::string& body_lines) {
  return "VERSION .7\n" + body_lines;
}

TEST_CASE("files that are not there, not files, or empty", "[pcd][errors]") {
  CHECK_THROWS_WITH(load_pcd_file(dir() + "/missing.pcd"),
                    Contains("missing.pcd: cannot read the PCD file (No such file or directory)"));
  CHECK_THROWS_WITH(load_pcd_file(dir()), Contains("is a directory, not a PCD file"));
  CHECK_THROWS_WITH(load_pcd_file("/dev/null"), Contains("is not a regular file"));
  CHECK_THAT(error_of("").what(), Contains("the file is empty (0 bytes)"));
}

TEST_CASE("garbage", "[pcd][errors]") {
  const PcdError text = error_of("hello world\nthis is not a point cloud\n");
  CHECK(text.where().line == 1);
  CHECK_THAT(text.message(), Contains("not a PCD file: the line starts with 'hello'"));
  std::string binary(300, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<char>(i * 37 + 11);
  CHECK_THAT(error_of(binary).message(), Contains("not a PCD file"));
  CHECK_THAT(error_of("# only a comment\n").message(),
             Contains("the header ends with the file, without a DATA line"));
}

TEST_CASE("truncated binary data", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary);
  const std::size_t data = test::data_offset(pcd);
  // PCL pads the file with zeros after the 512 data bytes: cut inside the data.
  const PcdError error = error_of(pcd.substr(0, data + 512 - 17));
  CHECK(error.where().byte == static_cast<std::int64_t>(data));
  CHECK_THAT(error.message(),
             Contains("binary data is truncated: POINTS 32 x 16-byte points = 512 bytes after "
                      "the header, the file has 495 bytes"));
  CHECK_THAT(error_of(pcd.substr(0, data)).message(), Contains("the file has 0 bytes"));
}

TEST_CASE("truncated or corrupt binary_compressed data", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary_compressed);
  const std::size_t data = test::data_offset(pcd);
  CHECK_THAT(error_of(pcd.substr(0, test::compressed_block_end(pcd) - 5)).message(),
             Contains("binary_compressed data is truncated: the block declares"));
  CHECK_THAT(error_of(pcd.substr(0, data + 5)).message(),
             Contains("its 8-byte size prefix (compressed and uncompressed size) needs 8 bytes "
                      "after the header, the file has 5 bytes"));
  auto with_u32 = [&](std::size_t at, std::uint32_t value) {
    std::string edited = pcd;
    std::memcpy(&edited[data + at], &value, 4);
    return edited;
  };
  CHECK_THAT(error_of(with_u32(4, 4096)).message(),
             Contains("the binary_compressed block says it decompresses to 4096 bytes, but the "
                      "header declares POINTS 32 x 16-byte points = 512 bytes"));
  CHECK_THAT(error_of(with_u32(0, 0)).message(), Contains("declares 0 compressed bytes"));
  CHECK_THAT(error_of(with_u32(0, 0xffffffffu)).message(), Contains("is truncated"));
  // A header that asks for more: 5 compressed bytes cannot make 64 MiB.
  std::string huge = test::replace_header_line(pcd, "WIDTH", "WIDTH 1048576");
  huge = test::replace_header_line(huge, "HEIGHT", "HEIGHT 4");
  huge = test::replace_header_line(huge, "POINTS", "POINTS 4194304");
  const std::size_t huge_data = test::data_offset(huge);
  const std::uint32_t sizes[2] = {5, 4194304u * 16};
  huge.replace(huge_data, 8, reinterpret_cast<const char*>(sizes), 8);
  huge.resize(huge_data + 13);
  CHECK_THAT(error_of(huge).message(),
             Contains("is corrupt: 5 bytes of LZF data cannot decompress to 67108864 bytes"));
}

TEST_CASE("header numbers that lie", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary);
  const PcdError points = error_of(test::replace_header_line(pcd, "POINTS", "POINTS 33"));
  CHECK(points.where().line == 10);
  CHECK_THAT(points.message(), Contains("POINTS 33 differs from WIDTH 8 x HEIGHT 4 = 32"));
  // Consistent but larger than the data.
  std::string more = test::replace_header_line(pcd, "POINTS", "POINTS 4000");
  more = test::replace_header_line(more, "WIDTH", "WIDTH 1000");
  CHECK_THAT(error_of(more).message(), Contains("binary data is truncated: POINTS 4000"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "POINTS", "POINTS -1")).message(),
             Contains("POINTS needs one whole number from 0 to 4294967295, not '-1'"));
  std::string beyond = test::replace_header_line(pcd, "POINTS", "POINTS 4294967295");
  beyond = test::replace_header_line(beyond, "WIDTH", "WIDTH 4294967295");
  beyond = test::replace_header_line(beyond, "HEIGHT", "HEIGHT 1");
  CHECK_THAT(error_of(beyond).message(),
             Contains("POINTS 4294967295 x 16-byte points = 68719476720 bytes, more than the "
                      "limit of 1073741824"));
  std::string overflow = test::replace_header_line(pcd, "WIDTH", "WIDTH 65536");
  overflow = test::replace_header_line(overflow, "HEIGHT", "HEIGHT 65536");
  overflow = test::replace_header_line(overflow, "POINTS", "POINTS 0");
  CHECK_THAT(error_of(overflow).message(),
             Contains("POINTS 0 differs from WIDTH 65536 x HEIGHT 65536 = 4294967296"));
}

TEST_CASE("SIZE, TYPE and COUNT that do not match FIELDS", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary);
  const PcdError size = error_of(test::replace_header_line(pcd, "SIZE", "SIZE 4 4 4"));
  CHECK(size.where().line == 4);
  CHECK_THAT(size.message(), Contains("SIZE has 3 values, but FIELDS (line 3) names 4 fields "
                                      "(x y z intensity)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "TYPE", "TYPE F F F F F")).message(),
             Contains("TYPE has 5 values, but FIELDS (line 3) names 4 fields"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "COUNT", "COUNT 1 1")).message(),
             Contains("COUNT has 2 values"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "SIZE", "SIZE 4 4 3 4")).message(),
             Contains("SIZE '3' of field 3 'z' is not 1, 2, 4 or 8 (bytes)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "SIZE", "SIZE 4 4 2 4")).message(),
             Contains("field 3 'z' is TYPE F with SIZE 2 (line 4): F takes SIZE 4 or 8"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "TYPE", "TYPE F F F X")).message(),
             Contains("TYPE 'X' of field 4 'intensity' is not F (float)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "COUNT", "COUNT 1 1 1 0")).message(),
             Contains("COUNT '0' of field 4 'intensity' is not a whole number from 1 to"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "COUNT", "COUNT 1 3 1 1")).message(),
             Contains("field 'y' is F4x3; x, y and z must be F4 (float32) or F8 (float64) with "
                      "COUNT 1"));
}

TEST_CASE("x, y, z missing, twice or not floats", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary);
  const PcdError no_x = error_of(test::replace_header_line(pcd, "FIELDS", "FIELDS a y z intensity"));
  CHECK(no_x.where().line == 3);
  CHECK_THAT(no_x.message(),
             Contains("no 'x' field (fields: a y z intensity); the planner needs x, y and z"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "FIELDS", "FIELDS x y z x")).message(),
             Contains("field 'x' appears twice (fields 1 and 4)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "TYPE", "TYPE I F F F")).message(),
             Contains("field 'x' is I4; x, y and z must be F4"));
}

TEST_CASE("header lines out of order, repeated, unknown or missing", "[pcd][errors]") {
  const std::string pcd = valid_file(PcdEncoding::binary);
  CHECK_THAT(error_of(test::replace_header_line(pcd, "VERSION", "VERSION .7\nWIDTH 8")).message(),
             Contains("a second WIDTH line (the first is line 3)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "VERSION", "VERSION .7\nFOO 1")).message(),
             Contains("'FOO' is not a PCD header keyword"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "VERSION", "VERSION .7\n \t")).message(),
             Contains("a line of only spaces, tabs or carriage returns inside the header"));
  const std::string late_count =
      test::replace_header_line(test::replace_header_line(pcd, "COUNT", ""), "POINTS",
                                "POINTS 32\nCOUNT 1 1 1 1");
  CHECK_THAT(error_of(late_count).message(), Contains("COUNT after POINTS (line 9)"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "SIZE", "")).message(),
             Contains("TYPE before SIZE"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "POINTS", "")).message(),
             Contains("DATA before POINTS"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "DATA", "DATA Binary")).message(),
             Contains("DATA 'Binary' is not ascii, binary or binary_compressed"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "VIEWPOINT", "VIEWPOINT 0 0 0")).message(),
             Contains("VIEWPOINT needs 7 numbers"));
  CHECK_THAT(error_of(test::replace_header_line(pcd, "WIDTH", "")).message(),
             Contains("HEIGHT without WIDTH"));
}

TEST_CASE("ASCII data that does not match the header", "[pcd][errors]") {
  const std::string head = header(
      "FIELDS x y z ring\nSIZE 4 4 4 1\nTYPE F F F U\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n");
  const PcdError short_line = error_of(head + "1 2 3 0\n4 5 6\n7 8 9 0\n");
  CHECK(short_line.where().line == 10);
  CHECK_THAT(short_line.message(),
             Contains("point 2 has 3 values, expected 4 (FIELDS x y z ring)"));
  CHECK_THAT(error_of(head + "1 2 3 0\n4 5 6 0 9\n").message(),
             Contains("point 2 has more than 4 values"));
  CHECK_THAT(error_of(head + "1 2 3 0\n4 five 6 0\n7 8 9 0\n").message(),
             Contains("value 2 'five' (field 'y') is not a number"));
  CHECK_THAT(error_of(head + "1 2 3 0\n4 5 6 256\n7 8 9 0\n").message(),
             Contains("value 4 '256' (field 'ring') does not fit its type U1"));
  CHECK_THAT(error_of(head + "1 2 1e39 0\n").message(), Contains("does not fit its type F4"));
  const PcdError few = error_of(head + "1 2 3 0\n\n4 5 6 1\n");
  CHECK(few.where().line == 12);
  CHECK_THAT(few.message(), Contains("the ascii data ends after 2 of the 3 points POINTS declares"));
  CHECK_THAT(error_of(head + "1 2 3 0\n4 5 6 1\n7 8 9 2\n1 1 1 1\n").message(),
             Contains("more ascii data after the 3 points POINTS declares"));
  CHECK_THAT(error_of(head + "1 2 3 0\n\r\n4 5 6 1\n7 8 9 2\n").message(),
             Contains("point 2 has 0 values"));
}

TEST_CASE("limits: fields, point size, cloud size", "[pcd][errors]") {
  PcdLimits small;
  small.max_fields = 3;
  CHECK_THAT(error_of(valid_file(PcdEncoding::ascii), small).message(),
             Contains("FIELDS names more than 3 fields (the limit)"));
  small = {};
  small.max_cloud_bytes = 100;
  CHECK_THAT(error_of(valid_file(PcdEncoding::ascii), small).message(),
             Contains("POINTS 32 x 16-byte points = 512 bytes, more than the limit of 100"));
  const std::string wide = header("FIELDS x y z f\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 200000\n"
                                  "WIDTH 1\nPOINTS 1\nDATA binary\n");
  CHECK_THAT(error_of(wide).message(),
             Contains("a point is 1600012 bytes (the sum of SIZE x COUNT), more than the limit"));
}

}  // namespace
}  // namespace flisp::pcd

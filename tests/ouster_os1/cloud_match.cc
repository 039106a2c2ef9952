#include "tests/ouster_os1/cloud_match.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace flisp::ouster::test {

namespace {

const flisp::msg::PointField* find(const flisp::msg::PointCloud& cloud, const std::string& name) {
  for (const auto& field : cloud.fields()) {
    if (field.name() == name) return &field;
  }
  return nullptr;
}

template <class T>
T value(const flisp::msg::PointCloud& cloud, const flisp::msg::PointField& field, uint32_t row,
        uint32_t col) {
  T v;
  std::memcpy(
      &v, cloud.data().data() + row * cloud.row_step() + col * cloud.point_step() + field.offset(),
      sizeof v);
  return v;
}

}  // namespace

std::string cloud_difference(const flisp::msg::PointCloud& actual,
                             const flisp::msg::PointCloud& expected, float tolerance_m) {
  std::ostringstream out;
  if (actual.height() != expected.height() || actual.width() != expected.width()) {
    out << "size " << actual.height() << "x" << actual.width() << " vs " << expected.height() << "x"
        << expected.width();
    return out.str();
  }
  if (actual.header().frame_id() != expected.header().frame_id()) return "frame_id differs";
  if (actual.header().stamp().sec() != expected.header().stamp().sec() ||
      actual.header().stamp().nanosec() != expected.header().stamp().nanosec()) {
    return "stamp differs";
  }
  if (actual.is_dense() != expected.is_dense()) return "is_dense differs";
  for (const auto& e : expected.fields()) {
    const flisp::msg::PointField* a = find(actual, e.name().to_string());
    if (a == nullptr) return "no field " + e.name().to_string();
    if (a->datatype() != e.datatype()) return "field " + e.name().to_string() + " has another type";
    for (uint32_t row = 0; row < expected.height(); ++row) {
      for (uint32_t col = 0; col < expected.width(); ++col) {
        bool same = true;
        double av = 0, ev = 0;
        switch (e.datatype()) {
          case flisp::msg::POINT_FIELD_FLOAT32: {
            const float af = value<float>(actual, *a, row, col);
            const float ef = value<float>(expected, e, row, col);
            av = af;
            ev = ef;
            const bool positional = e.name() == "x" || e.name() == "y" || e.name() == "z";
            same = std::isnan(ef) ? std::isnan(af)
                                  : std::abs(af - ef) <= (positional ? tolerance_m : 0.0f);
            break;
          }
          case flisp::msg::POINT_FIELD_UINT32:
            av = value<uint32_t>(actual, *a, row, col);
            ev = value<uint32_t>(expected, e, row, col);
            same = av == ev;
            break;
          case flisp::msg::POINT_FIELD_UINT16:
            av = value<uint16_t>(actual, *a, row, col);
            ev = value<uint16_t>(expected, e, row, col);
            same = av == ev;
            break;
          default:
            return "field " + e.name().to_string() + " of a type this check does not read";
        }
        if (!same) {
          out << "field " << e.name().to_string() << " at row " << row << ", column " << col << ": "
              << av << " vs " << ev;
          return out.str();
        }
      }
    }
  }
  return "";
}

int valid_points(const flisp::msg::PointCloud& cloud) {
  const flisp::msg::PointField* x = find(cloud, "x");
  int n = 0;
  for (uint32_t row = 0; row < cloud.height(); ++row) {
    for (uint32_t col = 0; col < cloud.width(); ++col)
      n += std::isfinite(value<float>(cloud, *x, row, col));
  }
  return n;
}

}  // namespace flisp::ouster::test

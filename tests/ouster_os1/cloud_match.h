// Compares two organized OS1 clouds field by field, by name (never fixed
// offsets): positions within a tolerance, NaN where the other is NaN, every
// other field exactly.
#pragma once

#include <string>

#include "flisp/msg/point_cloud.h"

namespace flisp::ouster::test {

/// "" when `actual` matches `expected`, else the first difference (field, row, column, values).
std::string cloud_difference(const flisp::msg::PointCloud& actual,
                             const flisp::msg::PointCloud& expected, float tolerance_m);

/// Points of a cloud with finite x.
int valid_points(const flisp::msg::PointCloud& cloud);

}  // namespace flisp::ouster::test

// Choosing which points of a cloud the monitor sends: the finite ones,
// evenly spaced in the cloud's order, at most a point budget (a 64 x 1024
// scan is 65536 points; the screens and the wireless bridge want fewer).
#pragma once

#include <cstddef>
#include <vector>

#include "flisp/msg/point_cloud.h"

namespace flisp::monitor_web {

/// Byte offsets into cloud.data() of the points kept: of the N points with
/// finite x, y, z, every ceil(N / budget)-th one from the first. Throws
/// std::invalid_argument (check_geometry's or XyzLayout's message) for an
/// inconsistent cloud; budget 0 keeps every finite point.
std::vector<std::size_t> select_points(const msg::PointCloud& cloud, std::size_t budget);

}  // namespace flisp::monitor_web

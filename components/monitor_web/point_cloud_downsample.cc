#include "components/monitor_web/point_cloud_downsample.h"

#include <cmath>
#include <stdexcept>

#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::monitor_web {

std::vector<std::size_t> select_points(const msg::PointCloud& cloud, std::size_t budget) {
  const std::string problem = cloud::check_geometry(cloud);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const cloud::XyzLayout layout = cloud::XyzLayout::of(cloud);
  std::vector<std::size_t> finite;
  finite.reserve(static_cast<std::size_t>(cloud.width()) * cloud.height());
  const uint8_t* data = cloud.data().data();
  for (uint32_t row = 0; row < cloud.height(); ++row) {
    for (uint32_t col = 0; col < cloud.width(); ++col) {
      const std::size_t start = static_cast<std::size_t>(row) * cloud.row_step() +
                                static_cast<std::size_t>(col) * layout.point_step;
      const uint8_t* point = data + start;
      if (std::isfinite(cloud::read_coordinate(point, layout.offsets[0], layout.is_double)) &&
          std::isfinite(cloud::read_coordinate(point, layout.offsets[1], layout.is_double)) &&
          std::isfinite(cloud::read_coordinate(point, layout.offsets[2], layout.is_double))) {
        finite.push_back(start);
      }
    }
  }
  if (budget == 0 || finite.size() <= budget) return finite;
  const std::size_t stride = (finite.size() + budget - 1) / budget;
  std::vector<std::size_t> kept;
  kept.reserve(budget);
  for (std::size_t i = 0; i < finite.size(); i += stride) kept.push_back(finite[i]);
  return kept;
}

}  // namespace flisp::monitor_web

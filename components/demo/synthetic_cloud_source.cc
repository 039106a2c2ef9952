// demo/synthetic_cloud_source: publishes an organized cloud shaped like one
// spinning-LiDAR scan of a cylinder around the sensor, at a fixed rate.
#include <cmath>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"

namespace flisp::demo {

struct SyntheticCloudParams {
  double rate_hz = 10.0;
  uint32_t rows = 64;
  uint32_t columns = 1024;
  double radius_m = 6.5;
  double vertical_fov_deg = 33.2;
  std::string frame_id = "lidar";

  void declare(core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "scans per second [Hz]").range(0.1, 100.0);
    d.field("rows", rows, "beams per scan").range(1, 512);
    d.field("columns", columns, "azimuth steps per scan").range(1, 4096);
    d.field("radius_m", radius_m, "radius of the cylinder scanned [m]").range(0.5, 200.0);
    d.field("vertical_fov_deg", vertical_fov_deg, "vertical field of view [deg]")
        .range(0.1, 180.0);
    d.field("frame_id", frame_id, "frame of the published cloud").non_empty();
  }
};

class SyntheticCloudSource : public core::Component {
 public:
  explicit SyntheticCloudSource(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<SyntheticCloudParams>()),
        template_(make_scan(params_)) {
    cloud_out_ = declare_output<msg::PointCloud>("cloud");
    declare_timer("scan", 1.0 / params_.rate_hz, [this] { publish_scan(); });
  }

 private:
  static msg::PointCloud make_scan(const SyntheticCloudParams& p) {
    msg::PointCloud cloud = cloud::make_xyzi_cloud(p.rows, p.columns);
    const double fov = p.vertical_fov_deg * M_PI / 180.0;
    for (uint32_t row = 0; row < p.rows; ++row) {
      const double elevation = p.rows == 1 ? 0.0 : fov / 2 - fov * row / (p.rows - 1);
      for (uint32_t col = 0; col < p.columns; ++col) {
        const double azimuth = 2.0 * M_PI * col / p.columns;
        cloud::set_xyzi(cloud, row, col, static_cast<float>(p.radius_m * std::cos(azimuth)),
                        static_cast<float>(p.radius_m * std::sin(azimuth)),
                        static_cast<float>(p.radius_m * std::tan(elevation)),
                        static_cast<float>(row));
      }
    }
    cloud.header().frame_id(p.frame_id);
    return cloud;
  }

  void publish_scan() {
    msg::PointCloud cloud = template_;
    cloud.header().stamp(core::to_msg_time(clock().now()));
    cloud_out_.publish(std::move(cloud));
  }

  SyntheticCloudParams params_;
  msg::PointCloud template_;
  core::Output<msg::PointCloud> cloud_out_;
};

}  // namespace flisp::demo

FLISP_REGISTER_COMPONENT("demo/synthetic_cloud_source", flisp::demo::SyntheticCloudSource,
                         "publishes a synthetic organized LiDAR-like cloud at a fixed rate")

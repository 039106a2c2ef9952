// demo/pcd_cloud_source: publishes the cloud of a PCD file at a fixed rate, on
// the same output as demo/synthetic_cloud_source, so config swaps them.
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"

namespace flisp::demo {

struct PcdCloudParams {
  std::string file;
  double rate_hz = 10.0;
  std::string frame_id = "lidar";

  void declare(core::ParameterDeclaration& d) {
    d.field("file", file, "PCD file with x, y, z (and optionally intensity) fields").non_empty();
    d.field("rate_hz", rate_hz, "publications per second [Hz]").range(0.1, 100.0);
    d.field("frame_id", frame_id, "frame of the published cloud").non_empty();
  }
};

class PcdCloudSource : public core::Component {
 public:
  explicit PcdCloudSource(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<PcdCloudParams>()), cloud_(load(params_)) {
    cloud_out_ = declare_output<msg::PointCloud>("cloud");
    declare_timer("publish", 1.0 / params_.rate_hz, [this] { publish(); });
  }

  void start() override {
    log().info(core::cat("publishing ", cloud_.width() * cloud_.height(), " points of ",
                         params_.file, " at ", params_.rate_hz, " Hz"));
  }

 private:
  static msg::PointCloud load(const PcdCloudParams& p) {
    pcl::PointCloud<pcl::PointXYZI> points;
    if (pcl::io::loadPCDFile(p.file, points) != 0) {
      throw core::ConfigError({}, "demo/pcd_cloud_source: cannot read PCD file '" + p.file + "'");
    }
    msg::PointCloud cloud = cloud::make_xyzi_cloud(points.height, points.width);
    for (uint32_t row = 0; row < points.height; ++row) {
      for (uint32_t col = 0; col < points.width; ++col) {
        const auto& pt = points[static_cast<std::size_t>(row) * points.width + col];
        cloud::set_xyzi(cloud, row, col, pt.x, pt.y, pt.z, pt.intensity);
      }
    }
    cloud.is_dense(points.is_dense);
    cloud.header().frame_id(p.frame_id);
    return cloud;
  }

  void publish() {
    msg::PointCloud cloud = cloud_;
    cloud.header().stamp(core::to_msg_time(clock().now()));
    cloud_out_.publish(std::move(cloud));
  }

  PcdCloudParams params_;
  msg::PointCloud cloud_;
  core::Output<msg::PointCloud> cloud_out_;
};

}  // namespace flisp::demo

FLISP_REGISTER_COMPONENT("demo/pcd_cloud_source", flisp::demo::PcdCloudSource,
                         "publishes the cloud of a PCD file at a fixed rate")

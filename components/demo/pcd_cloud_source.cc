// demo/pcd_cloud_source: publishes the cloud of a PCD file at a fixed rate, on
// the same output as demo/synthetic_cloud_source, so config swaps them. The file
// is read by components/pcd_io (any PCD encoding and field layout).
#include <string>

#include "components/pcd_io/pcd_frame.h"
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
    pcd::PcdFrame frame;
    try {
      frame = pcd::load_pcd_file(p.file);
    } catch (const pcd::PcdError& error) {
      throw core::ConfigError({}, std::string("demo/pcd_cloud_source: ") + error.what());
    }
    const auto rows = static_cast<uint32_t>(frame.rows);
    const auto cols = static_cast<uint32_t>(frame.cols);
    msg::PointCloud cloud = cloud::make_xyzi_cloud(rows, cols);
    for (uint32_t row = 0; row < rows; ++row) {
      for (uint32_t col = 0; col < cols; ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * cols + col;
        const float intensity = frame.intensity.empty() ? 0.0f : frame.intensity[i];
        cloud::set_xyzi(cloud, row, col, frame.xyz[3 * i], frame.xyz[3 * i + 1],
                        frame.xyz[3 * i + 2], intensity);
      }
    }
    cloud.is_dense(frame.finite_points() == frame.size());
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

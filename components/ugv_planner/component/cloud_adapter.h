// The planner's view of a flisp::msg::PointCloud: in place when x, y, z are
// float32 in the machine's byte order, else converted into a scratch buffer that
// is reused from frame to frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "components/ugv_planner/cloud_view.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::ugv {

class CloudAdapter {
 public:
  /// Sets `view` to the x, y, z of `cloud` and returns "", or returns what makes
  /// the cloud unreadable (sizes that do not add up, x/y/z missing or not
  /// float32/float64) and leaves `view` empty. float32 in the machine's byte
  /// order is read in place (the view points into `cloud`, which must outlive
  /// it); float64 or the other byte order is converted to float32 into the
  /// adapter's scratch buffer (valid until the next call), which grows to the
  /// largest cloud seen and is never shrunk. Organized iff height > 1.
  std::string view_of(const msg::PointCloud& cloud, CloudView& view);

  /// Whether the last successful view_of() had to convert (false: in place).
  bool last_converted() const { return last_converted_; }
  /// Floats the scratch buffer holds without reallocating (for tests).
  std::size_t scratch_capacity() const { return scratch_.capacity(); }

 private:
  std::vector<float> scratch_;
  bool last_converted_ = false;
};

/// True on a big-endian machine.
bool host_is_big_endian();

}  // namespace flisp::ugv

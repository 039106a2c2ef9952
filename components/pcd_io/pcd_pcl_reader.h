// The one place PCL reads a PCD file (internal): pcl::PCDReader's header and body
// readers over bytes that parse_pcd_header() and check_pcd_data() accepted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "components/pcd_io/pcd_frame.h"

namespace flisp::pcd {

/// Reads the checked bytes with PCL and fills frame.xyz (and frame.intensity).
/// Throws PcdError when PCL fails or reads the header differently from `header`.
void read_points_with_pcl(const PcdHeader& header, const std::uint8_t* data, std::size_t size,
                          const std::string& file, PcdFrame& frame);

}  // namespace flisp::pcd

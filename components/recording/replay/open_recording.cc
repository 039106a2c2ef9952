#include "components/recording/replay/open_recording.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "components/recording/mcap_source.h"
#include "components/rosbag/bag_source.h"

namespace flisp::recording::replay {

namespace {

const std::string kMcapMagic("\x89MCAP0\r\n", 8);
const std::string kBagMagic("#ROSBAG V2.0\n");

std::string hex_of(const std::string& bytes) {
  std::ostringstream out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out << (i ? " " : "") << std::hex << std::uppercase << std::setw(2) << std::setfill('0')
        << static_cast<unsigned>(static_cast<unsigned char>(bytes[i]));
  }
  return out.str();
}

}  // namespace

std::unique_ptr<MessageSource> open_recording(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::runtime_error("recording '" + path + "': cannot open: " + std::strerror(errno));
  }
  std::string head(kBagMagic.size(), '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  file.close();

  if (head.compare(0, kMcapMagic.size(), kMcapMagic) == 0) return open_mcap_source(path);
  // A bag plays every sensor_msgs/PointCloud2 and Imu topic under its own
  // name without the leading '/' (docs/rosbag.md); the player's renames give
  // them the deployment's names.
  if (head == kBagMagic) return rosbag::open_bag_source(path, rosbag::BagTopicSelection{});
  throw std::runtime_error("recording '" + path + "' is neither MCAP (magic " + hex_of(kMcapMagic) +
                           ") nor a ROS 1 bag (#ROSBAG V2.0): its first " +
                           std::to_string(head.size()) + " bytes are " +
                           (head.empty() ? "none (empty file)" : hex_of(head)));
}

}  // namespace flisp::recording::replay

// flisp bag info FILE.bag | flisp bag check FILE.bag [--topic BAG_TOPIC[=OUR_TOPIC]]...
// ROS 1 bags (components/rosbag, docs/rosbag.md): what a bag holds, and
// whether every selected message converts as an import would convert it.
#include <iostream>
#include <string>
#include <vector>

#include "apps/flisp/commands.h"
#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_source.h"
#include "components/rosbag/bag_summary.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp bag info FILE.bag\n"
    "       flisp bag check FILE.bag [--topic BAG_TOPIC[=OUR_TOPIC]]...\n"
    "ROS 1 bags (format 2.0; chunks uncompressed, bz2 or lz4).\n"
    "\n"
    "  info   topics with their ROS types, message counts and rates, the time span,\n"
    "         chunks and compression, and what each topic imports as; read from the\n"
    "         bag's index (no chunk is decompressed)\n"
    "  check  reads every selected message and converts it as an import does\n"
    "         (sensor_msgs/PointCloud2 -> flisp::msg::PointCloud, sensor_msgs/Imu ->\n"
    "         flisp::msg::Imu, as CDR); prints counts per topic, or the first error\n"
    "\n"
    "  --topic BAG_TOPIC=OUR_TOPIC  take BAG_TOPIC under our name OUR_TOPIC, e.g.\n"
    "         --topic /os1_cloud_node/points=ugv/lidar/points; BAG_TOPIC alone keeps its\n"
    "         name without the leading '/'. Repeat for more topics. Without any, every\n"
    "         PointCloud2 and Imu topic is taken under its own name minus the '/'.\n"
    "\n"
    "exit status: 0 ok, 1 the bag cannot be read or a message does not convert, 2 usage\n";

int usage_error(const std::string& message) {
  std::cerr << "flisp bag: " << message << "\n\n" << kUsage;
  return kExitUsage;
}

int check(const std::string& path, const rosbag::BagTopicSelection& selection) {
  const auto source = rosbag::open_bag_source(path, selection);
  std::vector<uint64_t> counts(source->topics().size(), 0);
  std::vector<uint64_t> bytes(source->topics().size(), 0);
  recording::RecordedMessage message;
  while (source->next(message)) {
    ++counts[message.topic_index];
    bytes[message.topic_index] += message.data.size();
  }
  std::cout << path << ": " << (source->end_time_ns() - source->start_time_ns()) * 1e-9 << " s\n";
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const recording::RecordedTopic& topic = source->topics()[i];
    std::cout << "  " << topic.topic << "  " << topic.dds_type_name << "  " << counts[i] << " msgs  "
              << static_cast<double>(bytes[i]) / 1e6 << " MB of CDR\n";
  }
  return kExitOk;
}

}  // namespace

int bag_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string& action = args[0];
  if (action != "info" && action != "check") return usage_error("unknown action '" + action + "'");
  std::string path;
  rosbag::BagTopicSelection selection;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--topic" && action == "check") {
      if (i + 1 == args.size()) return usage_error("--topic needs BAG_TOPIC[=OUR_TOPIC]");
      try {
        selection.topics.push_back(rosbag::parse_bag_topic_mapping(args[++i]));
      } catch (const std::invalid_argument& error) {
        return usage_error(error.what());
      }
    } else if (path.empty() && !args[i].empty() && args[i][0] != '-') {
      path = args[i];
    } else {
      return usage_error("unexpected argument '" + args[i] + "'");
    }
  }
  if (path.empty()) return usage_error("which bag? (FILE.bag)");
  try {
    if (action == "check") return check(path, selection);
    rosbag::print_bag_summary(std::cout, rosbag::summarize_bag(path));
    return kExitOk;
  } catch (const rosbag::BagError& error) {
    std::cerr << "flisp bag " << action << ": " << error.what() << "\n";
  } catch (const std::invalid_argument& error) {
    std::cerr << "flisp bag " << action << ": " << error.what() << "\n";
  }
  return kExitFailure;
}

}  // namespace flisp::apps

// flisp bag info FILE.bag | flisp bag check FILE.bag [--topic BAG_TOPIC[=OUR_TOPIC]]...
//                         | flisp bag import FILE.bag -o FILE.mcap [--topic ...] [--compression C]
// ROS 1 bags (components/rosbag, docs/rosbag.md): what a bag holds, whether
// every selected message converts, and the conversion into an MCAP recording.
#include <iostream>
#include <string>
#include <vector>

#include "apps/flisp/commands.h"
#include "components/recording/mcap_writer.h"
#include "components/recording/recorded_channel.h"
#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_source.h"
#include "components/rosbag/bag_summary.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp bag info FILE.bag\n"
    "       flisp bag check FILE.bag [--topic BAG_TOPIC[=OUR_TOPIC]]...\n"
    "       flisp bag import FILE.bag -o FILE.mcap [--topic BAG_TOPIC[=OUR_TOPIC]]...\n"
    "                        [--compression zstd|lz4|none]\n"
    "ROS 1 bags (format 2.0; chunks uncompressed, bz2 or lz4).\n"
    "\n"
    "  info   topics with their ROS types, message counts and rates, the time span,\n"
    "         chunks and compression, and what each topic imports as; read from the\n"
    "         bag's index (no chunk is decompressed)\n"
    "  check  reads every selected message and converts it as an import does\n"
    "         (sensor_msgs/PointCloud2 -> flisp::msg::PointCloud, sensor_msgs/Imu ->\n"
    "         flisp::msg::Imu, as CDR); prints counts per topic, or the first error\n"
    "  import converts the selected topics as check does and writes them into an\n"
    "         MCAP recording as `flisp record` would have recorded them (log time =\n"
    "         the bag's record time, publish time = the message's header stamp), for\n"
    "         `flisp replay` and the replay component; default compression zstd\n"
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

int import_bag(const std::string& path, const rosbag::BagTopicSelection& selection,
               const std::string& output, recording::mcap::Compression compression) {
  const auto source = rosbag::open_bag_source(path, selection);
  recording::mcap::McapWriterOptions options;
  options.compression = compression;
  recording::mcap::McapWriter writer(output, options);
  std::vector<uint16_t> channels;
  for (const recording::RecordedTopic& topic : source->topics()) {
    channels.push_back(recording::add_recorded_channel(writer, topic));
  }
  writer.add_metadata("flisp.recording", {{"source", path}, {"source_format", "ROS bag 2.0"}});
  std::vector<uint32_t> sequences(channels.size(), 0);
  recording::RecordedMessage message;
  uint64_t messages = 0;
  while (source->next(message)) {
    writer.write_message(channels[message.topic_index], sequences[message.topic_index]++,
                         static_cast<uint64_t>(message.log_time_ns),
                         static_cast<uint64_t>(message.publish_time_ns), message.data.data(),
                         message.data.size());
    ++messages;
  }
  writer.close();
  std::cout << path << " -> " << output << ": " << messages << " messages on " << channels.size()
            << " topics, " << static_cast<double>(writer.file_bytes()) / 1e6 << " MB\n";
  return kExitOk;
}

}  // namespace

int bag_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string& action = args[0];
  if (action != "info" && action != "check" && action != "import") {
    return usage_error("unknown action '" + action + "'");
  }
  std::string path;
  std::string output;
  auto compression = recording::mcap::Compression::kZstd;
  rosbag::BagTopicSelection selection;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (action == "import" && (args[i] == "-o" || args[i] == "--output")) {
      if (!has_value) return usage_error(args[i] + " needs FILE.mcap");
      output = args[++i];
    } else if (action == "import" && args[i] == "--compression") {
      if (!has_value) return usage_error("--compression needs zstd, lz4 or none");
      try {
        compression = recording::mcap::parse_compression_option(args[++i]);
      } catch (const std::invalid_argument& error) {
        return usage_error(error.what());
      }
    } else if (args[i] == "--topic" && action != "info") {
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
  if (action == "import" && output.empty()) return usage_error("import needs -o FILE.mcap");
  try {
    if (action == "check") return check(path, selection);
    if (action == "import") return import_bag(path, selection, output, compression);
    rosbag::print_bag_summary(std::cout, rosbag::summarize_bag(path));
    return kExitOk;
  } catch (const rosbag::BagError& error) {
    std::cerr << "flisp bag " << action << ": " << error.what() << "\n";
  } catch (const std::invalid_argument& error) {
    std::cerr << "flisp bag " << action << ": " << error.what() << "\n";
  } catch (const std::runtime_error& error) {  // the MCAP file cannot be written
    std::cerr << "flisp bag " << action << ": " << error.what() << "\n";
  }
  return kExitFailure;
}

}  // namespace flisp::apps

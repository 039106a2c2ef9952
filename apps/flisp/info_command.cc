// flisp info FILE...: what a recording holds (topics, types, counts, rates,
// duration, size, compression, chunks), like `ros2 bag info` / `mcap info`.
// One branch per file format: add a reader that fills a RecordingInfo.
#include <iostream>

#include "apps/flisp/commands.h"
#include "components/recording/mcap_error.h"
#include "components/recording/mcap_info.h"
#include "components/recording/recording_info.h"
#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_summary.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp info FILE... [--verify]\n"
    "Shows what a recording (MCAP, or a ROS 1 bag) holds. Figures come from the\n"
    "file's summary (a bag's index); a file without one (its recorder was killed)\n"
    "is scanned instead, and says so.\n"
    "  --verify   read every record and check every CRC (chunks, data section)\n";

// A bag's summary in the terms of a recording: its ROS topics as they are in
// the bag, and what `flisp bag import` would make of each.
recording::RecordingInfo bag_recording_info(const rosbag::BagSummary& bag) {
  recording::RecordingInfo info;
  info.path = bag.file;
  info.format = "ROS bag 2.0";
  info.file_size = bag.file_bytes;
  info.start_time_ns = bag.start_ns;
  info.end_time_ns = bag.end_ns;
  info.message_count = bag.messages;
  info.chunk_count = bag.chunks;
  for (const auto& [compression, chunks] : bag.compression) {
    info.chunks_by_compression[compression] = chunks.chunks;
    info.compressed_bytes += chunks.compressed_bytes;
    info.uncompressed_bytes += chunks.uncompressed_bytes;
  }
  for (const rosbag::BagTopicSummary& topic : bag.topics) {
    info.topics.push_back({topic.topic, topic.ros_type, "ros1", topic.messages});
    info.notes.push_back(topic.topic + ": " +
                         (topic.refusal.empty() ? "imports as " + topic.imports_as
                                                : "does not import: " + topic.refusal));
  }
  if (!bag.indexed) info.notes.push_back("no index (the bag was not closed): figures from a scan");
  return info;
}

}  // namespace

int info_command(const Args& args) {
  bool verify = false;
  std::vector<std::string> files;
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (arg == "--verify") {
      verify = true;
    } else if (arg.rfind("-", 0) == 0) {
      std::cerr << "flisp info: unknown option '" << arg << "'\n" << kUsage;
      return kExitUsage;
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  int status = kExitOk;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& file = files[i];
    if (i > 0) std::cout << "\n";
    try {
      recording::RecordingInfo info;
      if (recording::is_mcap_file(file)) {
        info = recording::read_mcap_info(file, verify);
      } else if (rosbag::is_ros_bag(file)) {
        info = bag_recording_info(rosbag::summarize_bag(file));
      } else {
        std::cerr << "flisp info: " << file
                  << ": not a recording this version reads (MCAP, ROS 1 bag 2.0)\n";
        status = kExitFailure;
        continue;
      }
      recording::print_recording_info(info, std::cout);
    } catch (const recording::mcap::McapError& error) {
      std::cerr << "flisp info: " << error.what() << "\n";
      status = kExitFailure;
    } catch (const rosbag::BagError& error) {
      std::cerr << "flisp info: " << error.what() << "\n";
      status = kExitFailure;
    }
  }
  return status;
}

}  // namespace flisp::apps

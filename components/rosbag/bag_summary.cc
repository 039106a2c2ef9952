#include "components/rosbag/bag_summary.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "components/rosbag/bag_reader.h"
#include "components/rosbag/ros_types.h"

namespace flisp::rosbag {

namespace {

std::string seconds(int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", static_cast<double>(ns) * 1e-9);
  return text;
}

std::string megabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MB", static_cast<double>(bytes) / 1e6);
  return text;
}

}  // namespace

bool is_ros_bag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char start[9] = {};
  return in.read(start, sizeof start) && std::string(start, sizeof start) == "#ROSBAG V";
}

BagSummary summarize_bag(const std::string& path) {
  const BagReader bag(path);
  BagSummary summary;
  summary.file = path;
  summary.file_bytes = bag.file_size();
  summary.indexed = bag.indexed();
  summary.chunks = bag.chunks().size();
  for (const BagChunk& chunk : bag.chunks()) {
    BagCompressionSummary& entry = summary.compression[chunk.compression];
    ++entry.chunks;
    entry.compressed_bytes += chunk.compressed_size;
    entry.uncompressed_bytes += chunk.uncompressed_size;
  }
  std::map<std::string, BagTopicSummary> topics;
  for (const BagConnection& connection : bag.connections()) {
    BagTopicSummary& topic = topics[connection.topic];
    topic.topic = connection.topic;
    topic.ros_type = connection.type;
    topic.md5sum = connection.md5sum;
    ++topic.connections;
    topic.refusal = import_refusal(connection);
    if (topic.refusal.empty()) topic.imports_as = find_importable_type(connection.type)->flisp_type;
  }
  const auto& index = bag.index();
  summary.messages = index.size();
  if (!index.empty()) {
    summary.start_ns = index.front().time_ns;
    summary.end_ns = index.back().time_ns;
  }
  for (const BagIndexEntry& entry : index) {  // time-ordered
    BagTopicSummary& topic = topics[bag.connections()[entry.connection].topic];
    if (topic.messages == 0) topic.first_ns = entry.time_ns;
    topic.last_ns = entry.time_ns;
    ++topic.messages;
  }
  for (auto& [name, topic] : topics) {
    if (topic.messages > 1 && topic.last_ns > topic.first_ns) {
      topic.rate_hz = static_cast<double>(topic.messages - 1) / (static_cast<double>(topic.last_ns - topic.first_ns) * 1e-9);
    }
    summary.topics.push_back(topic);
  }
  return summary;
}

void print_bag_summary(std::ostream& out, const BagSummary& summary) {
  out << "path:        " << summary.file << "\n"
      << "version:     2.0" << (summary.indexed ? "" : " (no index: chunks scanned)") << "\n"
      << "duration:    " << seconds(summary.end_ns - summary.start_ns) << " s\n"
      << "start:       " << seconds(summary.start_ns) << "\n"
      << "end:         " << seconds(summary.end_ns) << "\n"
      << "size:        " << megabytes(summary.file_bytes) << "\n"
      << "messages:    " << summary.messages << "\n"
      << "chunks:      " << summary.chunks << "\n"
      << "compression:";
  if (summary.compression.empty()) out << " none";
  for (const auto& [name, entry] : summary.compression) {
    char ratio[32] = "";
    if (entry.uncompressed_bytes > 0) {
      std::snprintf(ratio, sizeof ratio, ", %.1f %%", 100.0 * static_cast<double>(entry.compressed_bytes) /
                                                          static_cast<double>(entry.uncompressed_bytes));
    }
    out << " " << name << " [" << entry.chunks << " chunks, " << megabytes(entry.compressed_bytes) << " of "
        << megabytes(entry.uncompressed_bytes) << ratio << "]";
  }
  out << "\ntopics:\n";
  for (const BagTopicSummary& topic : summary.topics) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.2f Hz", topic.rate_hz);
    out << "  " << topic.topic << "  " << topic.ros_type << "  " << topic.messages << " msgs  " << rate;
    if (topic.connections > 1) out << "  " << topic.connections << " connections";
    out << "  -> " << (topic.imports_as.empty() ? "not imported: " + topic.refusal : topic.imports_as) << "\n";
  }
}

}  // namespace flisp::rosbag

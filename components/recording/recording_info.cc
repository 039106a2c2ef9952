#include "components/recording/recording_info.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iomanip>

namespace flisp::recording {

namespace {

std::string human_bytes(uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 4) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.2f %s", value, units[unit]);
  return text;
}

std::string utc_time(int64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  char frac[16];
  std::snprintf(frac, sizeof frac, ".%03d UTC", static_cast<int>((ns / 1000000) % 1000));
  return std::string(text) + frac + " (" + std::to_string(ns) + " ns)";
}

}  // namespace

void print_recording_info(const RecordingInfo& info, std::ostream& out) {
  const double duration_s = static_cast<double>(info.end_time_ns - info.start_time_ns) * 1e-9;
  out << "file:        " << info.path << "\n"
      << "format:      " << info.format << (info.writer.empty() ? "" : ", written by " + info.writer) << "\n"
      << "size:        " << human_bytes(info.file_size) << " (" << info.file_size << " bytes)\n";
  out << std::fixed << std::setprecision(3);
  if (info.message_count > 0) {
    out << "duration:    " << duration_s << " s\n"
        << "start:       " << utc_time(info.start_time_ns) << "\n"
        << "end:         " << utc_time(info.end_time_ns) << "\n";
  }
  out << "messages:    " << info.message_count << "\n"
      << "chunks:      " << info.chunk_count;
  if (!info.chunks_by_compression.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [name, count] : info.chunks_by_compression) {
      out << (first ? "" : ", ") << name << ": " << count;
      first = false;
    }
    out << ")";
  }
  out << "\n";
  if (info.uncompressed_bytes > 0) {
    out << "compression: " << human_bytes(info.compressed_bytes) << " stored for " << human_bytes(info.uncompressed_bytes)
        << " of records (" << std::setprecision(1)
        << 100.0 * static_cast<double>(info.compressed_bytes) / static_cast<double>(info.uncompressed_bytes) << " %)\n"
        << std::setprecision(3);
  }
  out << "topics:      " << info.topics.size() << "\n";
  std::size_t width = 5;
  for (const RecordingTopicInfo& t : info.topics) width = std::max(width, t.topic.size());
  for (const RecordingTopicInfo& t : info.topics) {
    out << "  " << std::left << std::setw(static_cast<int>(width)) << t.topic << std::right << "  " << std::setw(9)
        << t.message_count << " msgs";
    if (duration_s > 0) out << "  " << std::setw(9) << std::setprecision(2) << static_cast<double>(t.message_count) / duration_s << " Hz";
    out << std::setprecision(3) << "  " << t.type << " [" << t.message_encoding << "]\n";
  }
  for (const auto& [name, entries] : info.metadata) {
    out << "metadata " << name << ":\n";
    for (const auto& [key, value] : entries) out << "  " << key << ": " << value << "\n";
  }
  for (const std::string& note : info.notes) out << "note: " << note << "\n";
}

}  // namespace flisp::recording

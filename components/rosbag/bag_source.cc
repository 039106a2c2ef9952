#include "components/rosbag/bag_source.h"

#include <algorithm>
#include <utility>

#include "components/rosbag/cdr_message.h"
#include "components/rosbag/ros_sensor_msgs.h"
#include "core/type_info.h"

namespace flisp::rosbag {

namespace {

constexpr uint32_t kSkipped = UINT32_MAX;

int64_t stamp_ns(const msg::Header& header) {
  return int64_t{header.stamp().sec()} * 1'000'000'000 + header.stamp().nanosec();
}

class BagMessageSource : public recording::MessageSource {
 public:
  BagMessageSource(BagReader bag, const BagTopicSelection& selection) : bag_(std::move(bag)) {
    std::vector<uint32_t> topic_of_connection(bag_.connections().size(), kSkipped);
    for (const SelectedTopic& selected : select_topics(bag_, selection)) {
      const core::TypeInfo& info = core::type_info_by_name(selected.type->flisp_type);
      for (uint32_t connection : selected.connections) {
        topic_of_connection[connection] = static_cast<uint32_t>(topics_.size());
      }
      topics_.push_back({selected.topic, info.dds_type_name, info.idl_text});
      kinds_.push_back(selected.type->kind);
    }
    for (const BagIndexEntry& entry : bag_.index()) {
      const uint32_t topic = topic_of_connection[entry.connection];
      if (topic != kSkipped) entries_.push_back({entry, topic});
    }
  }

  const std::vector<recording::RecordedTopic>& topics() const override { return topics_; }

  bool next(recording::RecordedMessage& message) override {
    if (cursor_ >= entries_.size()) return false;
    const Entry& entry = entries_[cursor_];
    const BagMessage bag_message = bag_.read(entry.bag);
    message.topic_index = entry.topic;
    message.log_time_ns = bag_message.time_ns;
    try {
      if (kinds_[entry.topic] == ImportedKind::point_cloud) {
        const msg::PointCloud cloud = point_cloud_from_ros(bag_message.data, bag_message.size);
        message.publish_time_ns = stamp_ns(cloud.header());
        message.data = to_cdr(cloud);
      } else {
        const msg::Imu imu = imu_from_ros(bag_message.data, bag_message.size);
        message.publish_time_ns = stamp_ns(imu.header());
        message.data = to_cdr(imu);
      }
    } catch (const RosDecodeError& error) {
      throw BagError(bag_message.where, bag_message.connection->type + " on " + bag_message.connection->topic +
                                            ": " + error.what());
    }
    ++cursor_;
    return true;
  }

  void seek(int64_t time_ns) override {
    cursor_ = static_cast<std::size_t>(
        std::lower_bound(entries_.begin(), entries_.end(), time_ns,
                         [](const Entry& entry, int64_t t) { return entry.bag.time_ns < t; }) -
        entries_.begin());
  }

  int64_t start_time_ns() const override { return entries_.empty() ? 0 : entries_.front().bag.time_ns; }
  int64_t end_time_ns() const override { return entries_.empty() ? 0 : entries_.back().bag.time_ns; }

 private:
  struct Entry {
    BagIndexEntry bag;
    uint32_t topic;
  };

  BagReader bag_;
  std::vector<recording::RecordedTopic> topics_;
  std::vector<ImportedKind> kinds_;
  std::vector<Entry> entries_;  // selected messages, time-ordered
  std::size_t cursor_ = 0;
};

}  // namespace

std::unique_ptr<recording::MessageSource> open_bag_source(const std::string& path,
                                                           const BagTopicSelection& selection,
                                                           const BagLimits& limits) {
  return open_bag_source(BagReader(path, limits), selection);
}

std::unique_ptr<recording::MessageSource> open_bag_source(BagReader bag, const BagTopicSelection& selection) {
  return std::make_unique<BagMessageSource>(std::move(bag), selection);
}

}  // namespace flisp::rosbag

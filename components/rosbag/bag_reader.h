// Reads ROS 1 bag 2.0 files (formats.md; the paper's dataset): connections,
// chunks (none, bz2, lz4) and every message in record-time order, through the
// bag's index (connection and chunk info records at index_pos, index data
// records after each chunk), so opening reads no chunk. A bag without an index
// (index_pos 0: recording never closed) is scanned chunk by chunk instead.
//
//   flisp::rosbag::BagReader bag("run.bag");             // throws BagError
//   for (const auto& entry : bag.index()) {
//     const flisp::rosbag::BagMessage message = bag.read(entry);
//     ... message.connection->type, message.time_ns, message.data, message.size
//   }
//
// Anything malformed (truncation, bad lengths, unknown op or compression, a
// corrupt compressed chunk, sizes that disagree, an index that points at the
// wrong record) is a BagError naming the file, the byte offset and the record.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_input.h"

namespace flisp::rosbag {

/// "#ROSBAG V2.0\n", the first bytes of every bag this reader reads.
extern const char kBagMagic[];
constexpr std::size_t kBagMagicSize = 13;

struct BagLimits {
  /// Largest uncompressed chunk accepted (a chunk holds at least one whole
  /// message; an OS1-128 cloud at 2048 columns is 12.6 MB).
  uint64_t max_chunk_bytes = uint64_t{1} << 30;
};

/// One connection: a topic with its ROS type as one publisher wrote it.
struct BagConnection {
  uint32_t id = 0;                 ///< "conn" in the bag
  std::string topic;               ///< e.g. "/os1_cloud_node/points"
  std::string type;                ///< e.g. "sensor_msgs/PointCloud2"
  std::string md5sum;              ///< of the message definition
  std::string message_definition;  ///< the .msg text, dependencies included
  std::string callerid;            ///< publishing node, if recorded
  bool latching = false;
};

/// One chunk record.
struct BagChunk {
  uint64_t position = 0;           ///< file offset of the chunk record
  std::string compression;         ///< "none", "bz2" or "lz4"
  uint64_t compressed_size = 0;    ///< bytes in the file
  uint64_t uncompressed_size = 0;
  uint64_t data_offset = 0;        ///< file offset of the (compressed) records
  int64_t start_time_ns = 0;       ///< earliest and latest message time in it
  int64_t end_time_ns = 0;
  uint64_t message_count = 0;
};

/// Where one message is.
struct BagIndexEntry {
  int64_t time_ns = 0;      ///< record time (when the recorder received it)
  uint32_t connection = 0;  ///< index into connections()
  uint32_t chunk = 0;       ///< index into chunks()
  uint32_t offset = 0;      ///< of its message data record in the uncompressed chunk
};

/// One message's serialized ROS bytes.
struct BagMessage {
  const BagConnection* connection = nullptr;
  int64_t time_ns = 0;
  const uint8_t* data = nullptr;  ///< valid until the next read()
  std::size_t size = 0;
  BagLocation where;              ///< its message data record, for errors about its contents
};

class BagReader {
 public:
  /// Opens and indexes a bag file; throws BagError.
  explicit BagReader(const std::string& path, const BagLimits& limits = {});
  /// The same for bytes from `input`; `name` stands for the file in errors.
  BagReader(std::unique_ptr<BagInput> input, const std::string& name, const BagLimits& limits = {});
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;

  const std::string& file() const;
  uint64_t file_size() const;
  /// True when the bag had an index; false when its chunks were scanned.
  bool indexed() const;
  const std::vector<BagConnection>& connections() const;
  const std::vector<BagChunk>& chunks() const;
  /// Every message, ordered by record time (equal times in file order).
  const std::vector<BagIndexEntry>& index() const;
  /// Reads the message of an entry of index(), decompressing its chunk if it
  /// is not the one read last. Throws BagError.
  BagMessage read(const BagIndexEntry& entry);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flisp::rosbag

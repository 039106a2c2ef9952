#include "components/rosbag/bag_reader.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <utility>

#include "components/rosbag/bag_record.h"
#include "components/rosbag/chunk_decompress.h"

namespace flisp::rosbag {

const char kBagMagic[] = "#ROSBAG V2.0\n";

namespace {

// Sizes of one entry of an index data record (time, offset) and of a chunk
// info record (conn, count).
constexpr uint64_t kIndexEntryBytes = 12;
constexpr uint64_t kChunkInfoEntryBytes = 8;

// A chunk info record, kept until its chunk has been read.
struct ChunkInfo {
  uint64_t chunk_position = 0;
  int64_t start_time_ns = 0;
  int64_t end_time_ns = 0;
  std::map<uint32_t, uint64_t> counts;  // conn id -> messages in the chunk
  BagLocation where;
};

}  // namespace

struct BagReader::State {
  std::unique_ptr<BagInput> input;
  std::string file;
  BagLimits limits;
  bool indexed = false;
  std::vector<BagConnection> connections;
  std::map<uint32_t, uint32_t> connection_by_id;
  std::vector<BagChunk> chunks;
  std::vector<BagIndexEntry> index;
  uint32_t cached_chunk = UINT32_MAX;
  std::vector<uint8_t> chunk_data;

  BagLocation at(uint64_t byte, const std::string& record = "") const {
    return {file, static_cast<int64_t>(byte), -1, record};
  }

  void open();
  void read_index(uint64_t index_pos, const RecordFields& bag_header, uint64_t data_end);
  void scan(uint64_t from);
  void add_connection(const BagInput& source, const BagRecord& record);
  ChunkInfo parse_chunk_info(const BagRecord& record) const;
  BagChunk parse_chunk(const BagRecord& record) const;
  /// Reads the chunk record and the index data records after it; returns the
  /// offset after them. `from`: where the previous chunk's records ended.
  uint64_t read_chunk_index(const ChunkInfo& info, uint64_t from, uint64_t data_end);
  uint64_t parse_index_data(const BagRecord& record, uint32_t chunk_number);
  uint32_t connection_number(const RecordFields& fields) const;
  void load_chunk(uint32_t chunk_number);
  std::vector<uint8_t> decompress(const BagChunk& chunk) const;
};

void BagReader::State::open() {
  const uint64_t size = input->size();
  char magic[kBagMagicSize] = {};
  input->read(0, magic, std::min<uint64_t>(size, kBagMagicSize));
  if (size < kBagMagicSize || std::memcmp(magic, kBagMagic, kBagMagicSize) != 0) {
    const std::string start(magic, std::min<uint64_t>(size, kBagMagicSize));
    if (start.rfind("#ROSBAG V", 0) == 0) {
      throw BagError(at(0), "ROS bag version '" + start.substr(9, start.find('\n') - 9) +
                                "' is not supported (only 2.0)");
    }
    throw BagError(at(0), "not a ROS bag: it does not start with '#ROSBAG V2.0'");
  }
  const BagRecord header = read_record(*input, kBagMagicSize, {file, -1, -1, ""});
  if (header.op != kOpBagHeader) header.fields.fail("expected the bag header record here");
  const uint64_t index_pos = header.fields.u64("index_pos");
  if (index_pos == 0) {
    scan(header.end);
  } else {
    if (index_pos < header.end || index_pos >= size) {
      header.fields.fail("index_pos " + std::to_string(index_pos) + " lies outside the records (bytes " +
                         std::to_string(header.end) + " to " + std::to_string(size) +
                         "): the bag is truncated or corrupt");
    }
    read_index(index_pos, header.fields, index_pos);
  }
  std::stable_sort(index.begin(), index.end(), [](const BagIndexEntry& a, const BagIndexEntry& b) {
    return a.time_ns < b.time_ns;
  });
}

void BagReader::State::read_index(uint64_t index_pos, const RecordFields& bag_header, uint64_t data_end) {
  indexed = true;
  std::vector<ChunkInfo> infos;
  for (uint64_t pos = index_pos; pos < input->size();) {
    const BagRecord record = read_record(*input, pos, {file, -1, -1, ""});
    if (record.op == kOpConnection) {
      add_connection(*input, record);
    } else if (record.op == kOpChunkInfo) {
      infos.push_back(parse_chunk_info(record));
    } else {
      record.fields.fail("unexpected in the index section (only connection and chunk info records)");
    }
    pos = record.end;
  }
  const uint32_t conn_count = bag_header.u32("conn_count");
  const uint32_t chunk_count = bag_header.u32("chunk_count");
  if (connections.size() != conn_count || infos.size() != chunk_count) {
    bag_header.fail("says " + std::to_string(conn_count) + " connections and " +
                    std::to_string(chunk_count) + " chunks; the index at byte " +
                    std::to_string(index_pos) + " has " + std::to_string(connections.size()) +
                    " and " + std::to_string(infos.size()));
  }
  std::sort(infos.begin(), infos.end(), [](const ChunkInfo& a, const ChunkInfo& b) {
    return a.chunk_position < b.chunk_position;
  });
  uint64_t end = kBagMagicSize;
  for (const ChunkInfo& info : infos) end = read_chunk_index(info, end, data_end);
}

void BagReader::State::add_connection(const BagInput& source, const BagRecord& record) {
  const RecordFields& fields = record.fields;
  BagConnection connection;
  connection.id = fields.u32("conn");
  connection.topic = fields.text("topic");
  const std::vector<uint8_t> data = read_record_data(source, record);
  BagLocation where = fields.where();
  where.record += " (its connection header)";
  const RecordFields header = parse_fields(data.data(), data.size(), where);
  connection.type = header.text("type");
  connection.md5sum = header.text("md5sum");
  connection.message_definition = header.text("message_definition", true);
  connection.callerid = header.text("callerid", true);
  connection.latching = header.text("latching", true) == "1";
  const auto known = connection_by_id.find(connection.id);
  if (known != connection_by_id.end()) {
    // Scanned bags repeat each connection in every chunk and in the index.
    const BagConnection& same = connections[known->second];
    if (same.topic != connection.topic || same.type != connection.type || same.md5sum != connection.md5sum) {
      fields.fail("conn " + std::to_string(connection.id) + " is defined again with another topic or type (" +
                  connection.topic + ", " + connection.type + "; first " + same.topic + ", " + same.type + ")");
    }
    return;
  }
  connection_by_id[connection.id] = static_cast<uint32_t>(connections.size());
  connections.push_back(std::move(connection));
}

ChunkInfo BagReader::State::parse_chunk_info(const BagRecord& record) const {
  const RecordFields& fields = record.fields;
  const uint32_t version = fields.u32("ver");
  if (version != 1) fields.fail("version " + std::to_string(version) + " is not supported (only 1)");
  ChunkInfo info;
  info.chunk_position = fields.u64("chunk_pos");
  info.start_time_ns = fields.time_ns("start_time");
  info.end_time_ns = fields.time_ns("end_time");
  info.where = fields.where();
  const uint32_t count = fields.u32("count");
  if (record.data_size != count * kChunkInfoEntryBytes) {
    fields.fail("count " + std::to_string(count) + " needs " + std::to_string(count * kChunkInfoEntryBytes) +
                " bytes of data, the record has " + std::to_string(record.data_size));
  }
  const std::vector<uint8_t> data = read_record_data(*input, record);
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t conn = load_u32(data.data() + i * kChunkInfoEntryBytes);
    if (!info.counts.emplace(conn, load_u32(data.data() + i * kChunkInfoEntryBytes + 4)).second) {
      fields.fail("conn " + std::to_string(conn) + " is listed twice");
    }
  }
  return info;
}

BagChunk BagReader::State::parse_chunk(const BagRecord& record) const {
  const RecordFields& fields = record.fields;
  BagChunk chunk;
  chunk.position = static_cast<uint64_t>(fields.where().byte);
  chunk.compression = fields.text("compression");
  if (!known_compression(chunk.compression)) {
    fields.fail("unknown compression '" + chunk.compression + "' (this reader knows none, bz2, lz4)");
  }
  chunk.uncompressed_size = fields.u32("size");
  chunk.compressed_size = record.data_size;
  chunk.data_offset = record.data_offset;
  if (chunk.uncompressed_size > limits.max_chunk_bytes || chunk.compressed_size > limits.max_chunk_bytes) {
    fields.fail("chunk of " + std::to_string(std::max(chunk.uncompressed_size, chunk.compressed_size)) +
                " bytes exceeds the limit of " + std::to_string(limits.max_chunk_bytes));
  }
  if (chunk.compression == "none" && chunk.uncompressed_size != chunk.compressed_size) {
    fields.fail("uncompressed chunk holds " + std::to_string(chunk.compressed_size) +
                " bytes but its size field says " + std::to_string(chunk.uncompressed_size));
  }
  return chunk;
}

uint32_t BagReader::State::connection_number(const RecordFields& fields) const {
  const uint32_t conn = fields.u32("conn");
  const auto found = connection_by_id.find(conn);
  if (found == connection_by_id.end()) {
    fields.fail("conn " + std::to_string(conn) + " has no connection record");
  }
  return found->second;
}

uint64_t BagReader::State::read_chunk_index(const ChunkInfo& info, uint64_t from, uint64_t data_end) {
  if (info.chunk_position < from || info.chunk_position >= data_end) {
    throw BagError(info.where, "chunk_pos " + std::to_string(info.chunk_position) +
                                   " lies outside the chunk data not yet taken by other chunks (bytes " +
                                   std::to_string(from) + " to " + std::to_string(data_end) + ")");
  }
  const BagRecord record = read_record(*input, info.chunk_position, {file, -1, -1, ""});
  if (record.op != kOpChunk) {
    record.fields.fail("the chunk info record at byte " + std::to_string(info.where.byte) +
                       " points here, but this is no chunk record");
  }
  if (record.end > data_end) record.fields.fail("runs into the index at byte " + std::to_string(data_end));
  const auto chunk_number = static_cast<uint32_t>(chunks.size());
  BagChunk chunk = parse_chunk(record);
  chunk.start_time_ns = info.start_time_ns;
  chunk.end_time_ns = info.end_time_ns;
  chunks.push_back(chunk);
  // One index data record per connection in the chunk follows it.
  std::map<uint32_t, uint64_t> counts;
  uint64_t pos = record.end;
  for (std::size_t i = 0; i < info.counts.size(); ++i) {
    if (pos >= data_end) {
      throw BagError(at(pos, "index data record"),
                     "missing: the chunk at byte " + std::to_string(info.chunk_position) + " has " +
                         std::to_string(info.counts.size()) + " index data records, found " + std::to_string(i));
    }
    const BagRecord index_record = read_record(*input, pos, {file, -1, -1, ""});
    if (index_record.op != kOpIndexData) {
      index_record.fields.fail("expected index data record " + std::to_string(i + 1) + " of " +
                               std::to_string(info.counts.size()) + " of the chunk at byte " +
                               std::to_string(info.chunk_position));
    }
    if (index_record.end > data_end) index_record.fields.fail("runs into the index at byte " + std::to_string(data_end));
    const uint32_t conn = index_record.fields.u32("conn");
    counts[conn] += parse_index_data(index_record, chunk_number);
    pos = index_record.end;
  }
  if (counts != info.counts) {
    throw BagError(info.where, "its message counts per connection disagree with the index data records "
                               "after the chunk at byte " + std::to_string(info.chunk_position));
  }
  return pos;
}

uint64_t BagReader::State::parse_index_data(const BagRecord& record, uint32_t chunk_number) {
  const RecordFields& fields = record.fields;
  const uint32_t version = fields.u32("ver");
  if (version != 1) fields.fail("version " + std::to_string(version) + " is not supported (only 1)");
  const uint32_t connection = connection_number(fields);
  const uint32_t count = fields.u32("count");
  if (record.data_size != count * kIndexEntryBytes) {
    fields.fail("count " + std::to_string(count) + " needs " + std::to_string(count * kIndexEntryBytes) +
                " bytes of data, the record has " + std::to_string(record.data_size));
  }
  const std::vector<uint8_t> data = read_record_data(*input, record);
  BagChunk& chunk = chunks[chunk_number];
  for (uint32_t i = 0; i < count; ++i) {
    const uint8_t* entry = data.data() + i * kIndexEntryBytes;
    const uint32_t offset = load_u32(entry + 8);
    if (offset >= chunk.uncompressed_size) {
      fields.fail("entry " + std::to_string(i) + " points at byte " + std::to_string(offset) +
                  " of a chunk of " + std::to_string(chunk.uncompressed_size) + " bytes");
    }
    index.push_back({load_time_ns(entry), connection, chunk_number, offset});
  }
  chunk.message_count += count;
  return count;
}

void BagReader::State::scan(uint64_t from) {
  for (uint64_t pos = from; pos < input->size();) {
    const BagRecord record = read_record(*input, pos, {file, -1, -1, ""});
    pos = record.end;
    if (record.op == kOpConnection) {
      add_connection(*input, record);
      continue;
    }
    if (record.op == kOpIndexData || record.op == kOpChunkInfo) continue;  // rebuilt from the chunks
    if (record.op != kOpChunk) record.fields.fail("unexpected here (a chunk, index or connection record)");
    const auto chunk_number = static_cast<uint32_t>(chunks.size());
    chunks.push_back(parse_chunk(record));
    const std::vector<uint8_t> data = decompress(chunks.back());
    const std::unique_ptr<BagInput> records = memory_bag_input(data.data(), data.size());
    BagChunk& chunk = chunks.back();
    for (uint64_t inner = 0; inner < data.size();) {
      const BagRecord message = read_record(*records, inner, {file, -1, static_cast<int64_t>(chunk.position), ""});
      if (message.op == kOpConnection) {
        add_connection(*records, message);
      } else if (message.op == kOpMessageData) {
        const int64_t time_ns = message.fields.time_ns("time");
        index.push_back({time_ns, connection_number(message.fields), chunk_number, static_cast<uint32_t>(inner)});
        chunk.start_time_ns = chunk.message_count == 0 ? time_ns : std::min(chunk.start_time_ns, time_ns);
        chunk.end_time_ns = chunk.message_count == 0 ? time_ns : std::max(chunk.end_time_ns, time_ns);
        ++chunk.message_count;
      } else {
        message.fields.fail("unexpected inside a chunk (only connection and message data records)");
      }
      inner = message.end;
    }
  }
}

std::vector<uint8_t> BagReader::State::decompress(const BagChunk& chunk) const {
  std::vector<uint8_t> stored(chunk.compressed_size);
  input->read(chunk.data_offset, stored.data(), stored.size());
  if (chunk.compression == "none") return stored;
  return decompress_chunk(chunk.compression, stored.data(), stored.size(), chunk.uncompressed_size,
                          at(chunk.position, "chunk record"));
}

void BagReader::State::load_chunk(uint32_t chunk_number) {
  if (cached_chunk == chunk_number) return;
  cached_chunk = UINT32_MAX;
  chunk_data = decompress(chunks[chunk_number]);
  cached_chunk = chunk_number;
}

BagReader::BagReader(const std::string& path, const BagLimits& limits)
    : BagReader(open_bag_input(path), path, limits) {}

BagReader::BagReader(std::unique_ptr<BagInput> input, const std::string& name, const BagLimits& limits)
    : state_(std::make_unique<State>()) {
  state_->input = std::move(input);
  state_->file = name;
  state_->limits = limits;
  state_->open();
}

BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

const std::string& BagReader::file() const { return state_->file; }
uint64_t BagReader::file_size() const { return state_->input->size(); }
bool BagReader::indexed() const { return state_->indexed; }
const std::vector<BagConnection>& BagReader::connections() const { return state_->connections; }
const std::vector<BagChunk>& BagReader::chunks() const { return state_->chunks; }
const std::vector<BagIndexEntry>& BagReader::index() const { return state_->index; }

BagMessage BagReader::read(const BagIndexEntry& entry) {
  State& s = *state_;
  const BagChunk& chunk = s.chunks.at(entry.chunk);
  s.load_chunk(entry.chunk);
  const std::unique_ptr<BagInput> records = memory_bag_input(s.chunk_data.data(), s.chunk_data.size());
  const BagRecord record =
      read_record(*records, entry.offset, {s.file, -1, static_cast<int64_t>(chunk.position), ""});
  if (record.op != kOpMessageData) record.fields.fail("the index points here, but this is no message data record");
  const BagConnection& connection = s.connections.at(entry.connection);
  const uint32_t conn = record.fields.u32("conn");
  const int64_t time_ns = record.fields.time_ns("time");
  if (conn != connection.id || time_ns != entry.time_ns) {
    record.fields.fail("has conn " + std::to_string(conn) + " and time " + std::to_string(time_ns) +
                       " ns, the index says conn " + std::to_string(connection.id) + " and " +
                       std::to_string(entry.time_ns) + " ns");
  }
  return {&connection, time_ns, s.chunk_data.data() + record.data_offset, record.data_size, record.fields.where()};
}

}  // namespace flisp::rosbag

#include "components/rosbag/cdr_message.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

namespace flisp::rosbag {

namespace {

template <class Msg>
std::vector<uint8_t> serialize(const Msg& message) {
  std::vector<uint8_t> bytes(Msg::getCdrSerializedSize(message) + 4);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

}  // namespace

std::vector<uint8_t> to_cdr(const msg::PointCloud& cloud) { return serialize(cloud); }
std::vector<uint8_t> to_cdr(const msg::Imu& imu) { return serialize(imu); }

}  // namespace flisp::rosbag

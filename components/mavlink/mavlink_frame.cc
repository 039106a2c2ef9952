#include "components/mavlink/mavlink_frame.h"

#include <stdexcept>
#include <string>

#include "components/mavlink/mavlink_crc.h"

namespace flisp::mavlink {

namespace {

// CRC_EXTRA and lengths from common.xml / minimal.xml (formats.md's table).
constexpr MessageInfo kMessages[] = {
    {0, "HEARTBEAT", 50, 9, 9},
    {30, "ATTITUDE", 39, 28, 28},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53},
    {85, "POSITION_TARGET_LOCAL_NED", 140, 51, 51},
};

}  // namespace

const MessageInfo* message_info(std::uint32_t id) {
  for (const MessageInfo& info : kMessages) {
    if (info.id == id) return &info;
  }
  return nullptr;
}

std::vector<std::uint8_t> encode_frame(Sender& sender, std::uint32_t msgid, const Payload& payload) {
  const MessageInfo* info = message_info(msgid);
  if (info == nullptr) throw std::invalid_argument("MAVLink: no CRC_EXTRA for message id " + std::to_string(msgid));
  if (payload.size() > info->full_length) {
    throw std::invalid_argument(std::string("MAVLink: ") + info->name + " payload of " + std::to_string(payload.size()) +
                                " bytes, the message has " + std::to_string(info->full_length));
  }
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0) --length;

  std::vector<std::uint8_t> frame;
  frame.reserve(kHeaderSize + length + kChecksumSize);
  frame.push_back(kStx);
  frame.push_back(static_cast<std::uint8_t>(length));
  frame.push_back(0);  // incompat_flags: we do not sign
  frame.push_back(0);  // compat_flags
  frame.push_back(sender.next_seq++);
  frame.push_back(sender.sysid);
  frame.push_back(sender.compid);
  frame.push_back(static_cast<std::uint8_t>(msgid));
  frame.push_back(static_cast<std::uint8_t>(msgid >> 8));
  frame.push_back(static_cast<std::uint8_t>(msgid >> 16));
  frame.insert(frame.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length));
  std::uint16_t crc = crc_accumulate(frame.data() + 1, frame.size() - 1);
  crc = crc_accumulate(info->crc_extra, crc);
  frame.push_back(static_cast<std::uint8_t>(crc));
  frame.push_back(static_cast<std::uint8_t>(crc >> 8));
  return frame;
}

}  // namespace flisp::mavlink

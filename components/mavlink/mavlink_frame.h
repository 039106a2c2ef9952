// A MAVLink 2 frame (formats.md, "MAVLink 2"):
//   0xFD, len, incompat_flags, compat_flags, seq, sysid, compid, msgid (3 bytes LE),
//   payload[len], crc (2 bytes LE), [13-byte signature if incompat_flags & 0x01]
// The CRC covers bytes 1 to 9+len and then the message's CRC_EXTRA, so only
// messages in the table below (message_info) can be checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "components/mavlink/mavlink_bytes.h"

namespace flisp::mavlink {

constexpr std::uint8_t kStx = 0xFD;
constexpr std::size_t kHeaderSize = 10;     ///< 0xFD up to msgid
constexpr std::size_t kChecksumSize = 2;
constexpr std::size_t kSignatureSize = 13;  ///< link id, 6-byte timestamp, 6-byte signature
constexpr std::uint8_t kIncompatSigned = 0x01;
constexpr std::size_t kMaxPayload = 255;

/// What the CRC and the length checks need to know about a message id.
struct MessageInfo {
  std::uint32_t id;
  const char* name;
  std::uint8_t crc_extra;
  std::uint8_t base_length;  ///< payload length without extension fields
  std::uint8_t full_length;  ///< with extension fields: the longest valid payload
};

/// The messages this library knows (HEARTBEAT, ATTITUDE, LOCAL_POSITION_NED,
/// COMMAND_LONG, COMMAND_ACK, SET_POSITION_TARGET_LOCAL_NED,
/// POSITION_TARGET_LOCAL_NED); nullptr for any other id.
const MessageInfo* message_info(std::uint32_t id);

/// One decoded frame. `payload` is padded with zeros to the message's full length.
struct Frame {
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t seq = 0;
  std::uint8_t sysid = 0;
  std::uint8_t compid = 0;
  std::uint32_t msgid = 0;
  Payload payload;
  std::uint8_t wire_length = 0;  ///< payload bytes on the wire, after zero trimming
};

/// Who sends: our system and component ids and the running sequence number.
struct Sender {
  std::uint8_t sysid = 1;
  std::uint8_t compid = 1;
  std::uint8_t next_seq = 0;  ///< used, then incremented mod 256, by encode_frame
};

/// A frame of message `msgid` (which must be in message_info's table, else
/// std::invalid_argument) with `payload` (at most the message's full length,
/// else std::invalid_argument), its trailing zero bytes cut (byte 0 always
/// stays), unsigned, compat flags 0.
std::vector<std::uint8_t> encode_frame(Sender& sender, std::uint32_t msgid, const Payload& payload);

}  // namespace flisp::mavlink

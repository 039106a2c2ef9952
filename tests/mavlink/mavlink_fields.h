// Test support: a decoded frame as "field -> value" text, named and formatted as
// tests/node/check_mavlink.mjs prints node-mavlink's view (common.xml names,
// integers in decimal, floats as their IEEE bits "0x%08x"), so the two can be
// compared field by field; and the sample messages the tests encode.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_frame.h"

namespace flisp::mavlink::test {

using Fields = std::map<std::string, std::string>;

/// "name" (e.g. "HEARTBEAT"), "seq", "sysid", "compid" and every message field.
Fields frame_fields(const Frame& frame);
/// One node line "NAME seq=N sysid=N compid=N field=value ..." as Fields.
Fields parse_fields_line(const std::string& line);

/// One frame of every message kind (two COMMAND_ACKs: with and without the
/// extension fields) with values in most fields and zeros at some payload ends.
std::vector<std::vector<std::uint8_t>> sample_frames(Sender& sender);

}  // namespace flisp::mavlink::test

// How a recorded topic is written into an MCAP file, the one convention that
// `flisp record` and `flisp bag import` share and open_mcap_source reads back:
// an "omgidl" schema named by the IDL type name (what Foxglove's omgidl parser
// looks up in the text), a "cdr" channel, the DDS type name with its hash in
// the channel metadata "dds_type_name".
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "components/recording/mcap_writer.h"
#include "components/recording/message_source.h"

namespace flisp::recording {

/// Adds the schema (none when the IDL text is empty) and the channel of
/// `topic`; returns the channel id. `metadata` is stored with the channel.
uint16_t add_recorded_channel(mcap::McapWriter& writer, const RecordedTopic& topic,
                              std::map<std::string, std::string> metadata = {});

}  // namespace flisp::recording

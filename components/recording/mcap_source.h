// An MCAP recording as a MessageSource: its CDR channels' messages in log-time
// order, with seek. Uses the summary's chunk and message indexes when the file
// has them; otherwise (a file whose writer was stopped) it refuses with a hint
// to `flisp record --recover`.
#pragma once

#include <memory>
#include <string>

#include "components/recording/message_source.h"

namespace flisp::recording {

/// Channels whose message_encoding is not "cdr" are left out. The topic's
/// dds_type_name is the channel's "dds_type_name" metadata, else the schema's
/// name; idl_text is the schema's data when its encoding is "omgidl".
/// Throws mcap::McapError (a std::runtime_error) naming file, offset and record.
std::unique_ptr<MessageSource> open_mcap_source(const std::string& path);

}  // namespace flisp::recording

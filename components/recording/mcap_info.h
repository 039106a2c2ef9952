// `flisp info` for MCAP: the figures from the summary (Statistics, ChunkIndexes,
// Metadata) when the file has one, else from a scan of every record, which
// the notes then say.
#pragma once

#include <string>

#include "components/recording/recording_info.h"

namespace flisp::recording {

/// True when the file starts with the MCAP magic.
bool is_mcap_file(const std::string& path);

/// With `verify`, also scans the whole file: every record, every chunk's CRC and
/// the DataEnd CRC. Throws mcap::McapError on malformed data.
RecordingInfo read_mcap_info(const std::string& path, bool verify);

}  // namespace flisp::recording

// Rebuilds an MCAP file whose writer died (SIGKILL, power loss): every complete
// chunk whose CRC checks is kept, with its Schemas, Channels and Metadata; the
// cut-off tail (a truncated last chunk) is dropped; then fresh MessageIndexes,
// DataEnd, summary and footer are written. What `flisp record --recover` runs.
#pragma once

#include <cstdint>
#include <string>

namespace flisp::recording::mcap {

struct RecoverReport {
  uint64_t chunks_kept = 0;
  uint64_t messages_kept = 0;
  uint64_t metadata_kept = 0;
  bool had_data_end = false;     ///< the data section was complete (only the summary was damaged or missing)
  uint64_t bytes_dropped = 0;    ///< from where the good records end to the end of the input
  std::string stopped_because;   ///< why the kept part ends ("" when the data section was complete)
  /// Complete Message records found in the readable start of the dropped chunk:
  /// lost, and a lower bound (the rest of that chunk cannot be read).
  uint64_t messages_lost_at_least = 0;
  bool dropped_a_chunk = false;
};

/// Reads `input` and writes the rebuilt file to `output` (may equal `input`:
/// then a temporary file replaces it only once complete). Throws McapError
/// when `input` is not MCAP at all (bad magic or Header).
RecoverReport recover_mcap(const std::string& input, const std::string& output);

}  // namespace flisp::recording::mcap

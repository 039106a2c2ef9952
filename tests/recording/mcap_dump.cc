// mcap_dump FILE: one line per message as our reader (open_mcap_source) gives
// them, for comparison with the independent reader (tests/node/check_mcap.mjs):
//   TOPIC LOG_TIME PUBLISH_TIME SIZE CRC32_OF_DATA
#include <zlib.h>

#include <exception>
#include <iostream>

#include "components/recording/mcap_source.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mcap_dump FILE.mcap\n";
    return 2;
  }
  try {
    auto source = flisp::recording::open_mcap_source(argv[1]);
    flisp::recording::RecordedMessage m;
    while (source->next(m)) {
      const auto crc = crc32(0, m.data.data(), static_cast<uInt>(m.data.size()));
      std::cout << source->topics()[m.topic_index].topic << " " << m.log_time_ns << " " << m.publish_time_ns << " "
                << m.data.size() << " " << crc << "\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "mcap_dump: " << error.what() << "\n";
    return 1;
  }
  return 0;
}

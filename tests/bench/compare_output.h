// Writes a `flisp bench compare` run into its output folder: report.md,
// report.json and the PNG plots.
#pragma once

#include <string>
#include <vector>

#include "tests/bench/compare_run.h"

namespace flisp::bench {

struct CompareOutput {
  std::string markdown;            ///< report.md's text
  std::vector<std::string> files;  ///< names written into the folder
};

/// Creates `directory` when missing; throws std::runtime_error naming the file
/// or folder that could not be written.
CompareOutput write_compare_output(const CompareResults& results, const std::string& directory,
                                   const std::string& command);

}  // namespace flisp::bench

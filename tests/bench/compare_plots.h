// `flisp bench compare`'s PNG plots (OpenCV): runtime distributions on a log
// time axis (as the paper's Fig. 16, with the baselines beside FLISP),
// histograms per scenario, and plan views of each scenario's first trial.
#pragma once

#include <string>
#include <vector>

#include "tests/bench/compare_stats.h"

namespace flisp::bench {

/// Writes the PNGs into `directory` (which exists) and returns their file names;
/// throws std::runtime_error naming a file that could not be written.
std::vector<std::string> write_plots(const CompareResults& results, const CompareSummary& summary,
                                     const std::string& directory);

}  // namespace flisp::bench

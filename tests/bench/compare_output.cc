#include "tests/bench/compare_output.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/bench/compare_plots.h"
#include "tests/bench/compare_report.h"

namespace flisp::bench {

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path);
}

}  // namespace

CompareOutput write_compare_output(const CompareResults& results, const std::string& directory,
                                   const std::string& command) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw std::runtime_error("cannot create the output folder " + directory + ": " + error.message());
  const CompareSummary summary = summarize(results);
  CompareOutput out;
  out.markdown = markdown_report(results, summary, command);
  write_text(directory + "/report.md", out.markdown);
  write_text(directory + "/report.json", json_report(results, summary, command));
  out.files = {"report.md", "report.json"};
  for (const std::string& png : write_plots(results, summary, directory)) out.files.push_back(png);
  return out;
}

}  // namespace flisp::bench

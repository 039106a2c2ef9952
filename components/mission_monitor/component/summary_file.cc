#include "components/mission_monitor/component/summary_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace flisp::mission {

std::string unwritable_reason(const std::string& path) {
  const std::filesystem::path file(path);
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    return "directory " + dir.string() + " does not exist";
  }
  if (std::filesystem::is_directory(file, error)) return "it is a directory";
  if (access(dir.c_str(), W_OK) != 0) {
    return "cannot write in " + dir.string() + " (" + std::strerror(errno) + ")";
  }
  return "";
}

void write_summary_file(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      throw std::runtime_error("cannot write the summary file " + temporary + ": " +
                               std::strerror(errno));
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " +
                             std::strerror(errno));
  }
}

}  // namespace flisp::mission

#include "core/supervisor/shm_leftovers.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <thread>

extern char** environ;

namespace flisp::core::supervisor {

namespace {

constexpr const char* kDevShm = "/dev/shm";
constexpr std::chrono::seconds kToolTimeout{30};

bool starts_with(const std::string& text, const std::string& start) {
  return text.compare(0, start.size(), start) == 0;
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

std::vector<std::string> list_directory(const std::string& path) {
  std::vector<std::string> names;
  DIR* dir = opendir(path.c_str());
  if (dir == nullptr) return names;
  while (const dirent* entry = readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  closedir(dir);
  return names;
}

/// Our candidates: Fast DDS names, regular files owned by this user.
std::set<std::string> candidate_files(const std::string& directory) {
  std::set<std::string> files;
  for (const std::string& name : list_directory(directory)) {
    if (!is_dds_shm_file(name)) continue;
    struct stat info {};
    if (lstat((directory + "/" + name).c_str(), &info) != 0) continue;
    if (S_ISREG(info.st_mode) && info.st_uid == geteuid()) files.insert(name);
  }
  return files;
}

/// File names directly inside `directory` that `pid` has open, then mapped (in
/// that order: a creator closes its descriptor only after mapping).
std::vector<std::string> files_used_by(const std::string& pid, const std::string& directory) {
  std::vector<std::string> names;
  const std::string dir_prefix = directory + "/";
  auto add = [&](const std::string& path) {
    if (!starts_with(path, dir_prefix)) return;
    const std::string name = path.substr(dir_prefix.size());
    if (!name.empty() && name.find('/') == std::string::npos) names.push_back(name);
  };
  const std::string fd_dir = "/proc/" + pid + "/fd";
  for (const std::string& fd : list_directory(fd_dir)) {
    char target[4096];
    const ssize_t n = readlink((fd_dir + "/" + fd).c_str(), target, sizeof target - 1);
    if (n > 0) add(std::string(target, static_cast<std::size_t>(n)));
  }
  std::ifstream maps("/proc/" + pid + "/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const std::size_t slash = line.find(" /");
    if (slash == std::string::npos) continue;
    std::string path = line.substr(slash + 1);
    if (ends_with(path, " (deleted)")) continue;  // already unlinked
    add(path);
  }
  return names;
}

/// Groups (dds_shm_group) that some live process visible in /proc uses.
std::set<std::string> groups_in_use(const std::string& directory) {
  std::set<std::string> groups;
  for (const std::string& pid : list_directory("/proc")) {
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    for (const std::string& name : files_used_by(pid, directory)) {
      if (is_dds_shm_file(name)) groups.insert(dds_shm_group(name));
    }
  }
  return groups;
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
    const std::string candidate = dir + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return "";
}

/// Runs `tool shm clean` with output discarded; false if it could not run or failed.
bool run_fastdds_clean(const std::string& tool) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attributes);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);  // our callers block SIGTERM
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  std::string arg0 = tool, arg1 = "shm", arg2 = "clean";
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), nullptr};
  pid_t pid = -1;
  const int error = posix_spawn(&pid, tool.c_str(), &actions, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + kToolTimeout;
  int status = 0;
  while (true) {
    const pid_t result = waitpid(pid, &status, WNOHANG);
    if (result == pid) break;
    if (result < 0 && errno != EINTR) return false;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

bool is_dds_shm_file(const std::string& file_name) {
  return starts_with(file_name, "fastrtps_") || starts_with(file_name, "sem.fastrtps_") ||
         starts_with(file_name, "fast_datasharing_");
}

std::string dds_shm_group(const std::string& file_name) {
  std::string group = file_name;
  if (starts_with(group, "sem.") && ends_with(group, "_mutex")) {
    group = group.substr(4, group.size() - 4 - 6);
  } else if (ends_with(group, "_el") || ends_with(group, "_sl")) {
    group.resize(group.size() - 3);
  }
  return group;
}

ShmCleanupReport remove_unused_dds_shm_files(const ShmCleanupOptions& options) {
  ShmCleanupReport report;
  const std::string& directory = options.directory;
  const std::set<std::string> before = candidate_files(directory);
  if (before.empty()) return report;
  if (options.use_fastdds_tool && directory == kDevShm) {
    const std::string tool = find_on_path("fastdds");
    if (!tool.empty() && run_fastdds_clean(tool)) report.tool = tool;
  }
  // List first, then look for users: a file listed here is held (open or mapped)
  // by its creator from the moment it exists, so a file in creation is never taken
  // for a leftover; one created after the listing is not considered at all.
  const std::set<std::string> remaining = candidate_files(directory);
  const std::set<std::string> in_use = groups_in_use(directory);
  for (const std::string& name : remaining) {
    if (in_use.count(dds_shm_group(name)) > 0) {
      report.in_use.push_back(name);
      continue;
    }
    if (unlink((directory + "/" + name).c_str()) != 0 && errno != ENOENT) {
      report.errors.push_back(name + ": " + std::strerror(errno));
    }
  }
  for (const std::string& name : before) {
    if (access((directory + "/" + name).c_str(), F_OK) != 0) report.removed.push_back(name);
  }
  return report;
}

std::vector<std::string> dds_shm_files_used_by(pid_t pid, const std::string& directory) {
  std::set<std::string> names;
  for (const std::string& name : files_used_by(std::to_string(pid), directory)) {
    if (is_dds_shm_file(name)) names.insert(name);
  }
  return {names.begin(), names.end()};
}

}  // namespace flisp::core::supervisor

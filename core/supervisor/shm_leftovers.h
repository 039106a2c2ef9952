// Fast DDS shared-memory files left behind by processes that died without
// deleting their participants (SIGKILL, crash): segments `fastrtps_<id>`, ports
// `fastrtps_port<N>`, their lock files `..._el`/`..._sl`, port mutexes
// `sem.fastrtps_port<N>_mutex` and data-sharing pools `fast_datasharing_<guid>...`.
// Plain POSIX and /proc; no DDS.
//
//   const ShmCleanupReport report = remove_unused_dds_shm_files();
//   std::cout << "removed " << report.removed.size() << " files\n";
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace flisp::core::supervisor {

/// True for the names Fast DDS gives its shared-memory files: they start with
/// "fastrtps_", "sem.fastrtps_" or "fast_datasharing_".
bool is_dds_shm_file(const std::string& file_name);

/// The name that a file and its companions share: "sem.X_mutex", "X_el", "X_sl"
/// and "X" all give "X".
std::string dds_shm_group(const std::string& file_name);

struct ShmCleanupOptions {
  std::string directory = "/dev/shm";
  /// First run `fastdds shm clean` (Debian package fastdds-tools) when it is on
  /// PATH; it only applies to /dev/shm and judges segments and ports by their
  /// lock files. The own check below then handles what it leaves (notably
  /// fast_datasharing_* pools, which the 2.9 tool does not know).
  bool use_fastdds_tool = true;
};

struct ShmCleanupReport {
  std::vector<std::string> removed;  ///< file names gone after the cleanup
  std::vector<std::string> in_use;   ///< file names kept: their group is in use
  std::vector<std::string> errors;   ///< "name: reason" for files that could not be removed
  std::string tool;                  ///< path of the `fastdds` tool that ran, "" if none
};

/// Removes the Fast DDS shared-memory files of `options.directory` that are
/// owned by this user and no longer in use. A file is in use when any live
/// process has a file of its group (dds_shm_group) open or mapped, as listed in
/// /proc/<pid>/fd and /proc/<pid>/maps; processes of other users that /proc
/// does not show are not seen, which is why other users' files are left alone.
/// Never throws.
ShmCleanupReport remove_unused_dds_shm_files(const ShmCleanupOptions& options = {});

/// Names of the Fast DDS shared-memory files in `directory` that process `pid`
/// has open or mapped now (empty when it does not exist). For tests and reports.
std::vector<std::string> dds_shm_files_used_by(pid_t pid,
                                               const std::string& directory = "/dev/shm");

}  // namespace flisp::core::supervisor

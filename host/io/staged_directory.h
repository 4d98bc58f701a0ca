// An output folder replaced as a whole: the new content is written into a staging folder beside it,
// which then takes the old folder's place in one atomic exchange (renameat2 RENAME_EXCHANGE), so a
// reader — or a bake killed half way — sees the earlier result or the new one, never a mix.
//
// One writer per folder: the owner holds flock(2) on a lock file beside it, `.DIR.lock`, which
// says who it is (pid, start time, staging folder, command). A second writer refuses, naming the
// first (it does not wait). Whoever holds the lock owns every `.DIR.staging-XXXXXX`, so the ones it
// finds are stale (left by a killed bake: the kernel released its lock) and it removes them.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace radbake {

class StagedDirectory {
 public:
  // Takes the folder's lock, removes stale staging folders and creates this one beside `target`
  // (same file system, so the exchange is a rename), making target's missing parent folders
  // first, as `mkdir -p` would (io/missing_folders.h). Throws std::runtime_error naming the folder
  // when a parent cannot be made or is not writable, when `target` exists and is not a folder, or
  // naming the other writer (pid, start, command) when one holds the lock.
  explicit StagedDirectory(std::filesystem::path target);
  // Without commit(): the staging folder is removed, so are the parent folders the constructor
  // made (while empty), and `target` is untouched. Always: the lock file goes, and the lock with it.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write the new content here
  const std::filesystem::path& target() const { return target_; }
  // How many stale staging folders the constructor removed.
  std::size_t reclaimed() const { return reclaimed_; }

  // Puts the staging folder in target's place and removes the old content. Throws
  // std::runtime_error if the exchange fails (target is then untouched).
  void commit();

 private:
  void release_lock();

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_path_;
  int lock_fd_ = -1;
  std::size_t reclaimed_ = 0;
  std::vector<std::filesystem::path> made_folders_;  // outermost first
  bool committed_ = false;
};

// The lock file and the staging-folder pattern of an output folder: `.DIR.lock`, and whether
// `name` is one of DIR's staging folders (`.DIR.staging-` and mkdtemp's six characters).
std::filesystem::path staging_lock_path(const std::filesystem::path& target);
bool is_staging_folder_of(const std::filesystem::path& target, const std::string& name);

}  // namespace radbake

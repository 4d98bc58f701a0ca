// An output folder replaced as a whole: the new content is written into a staging folder beside it,
// which then takes the old folder's place in one atomic exchange (renameat2 RENAME_EXCHANGE), so a
// reader — or a bake killed half way — sees the earlier result or the new one, never a mix.
#pragma once

#include <filesystem>
#include <vector>

namespace radbake {

class StagedDirectory {
 public:
  // Creates the staging folder beside `target` (same file system, so the exchange is a rename),
  // making target's missing parent folders first, as `mkdir -p` would (io/missing_folders.h).
  // Throws std::runtime_error naming the folder when a parent cannot be made or is not writable,
  // or when `target` exists and is not a folder.
  explicit StagedDirectory(std::filesystem::path target);
  // Without commit(): the staging folder is removed, so are the parent folders the constructor
  // made (while empty), and `target` is untouched.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write the new content here
  const std::filesystem::path& target() const { return target_; }

  // Puts the staging folder in target's place and removes the old content. Throws
  // std::runtime_error if the exchange fails (target is then untouched).
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> made_folders_;  // outermost first
  bool committed_ = false;
};

}  // namespace radbake

// The files a scene file names (an OBJ's material libraries, a glTF's external buffers and
// images): read beside it on disk, or handed over in memory (load_scene(InMemoryScene), the fuzz
// targets' way in). The loaders read them only through here, so both ways run the same code.
// Internal to radbake_scene.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace radbake::scene {

class SideFiles {
 public:
  // On disk: names are relative to `directory` (the scene file's).
  explicit SideFiles(std::filesystem::path directory) : directory_(std::move(directory)) {}
  // In memory: name → bytes, with no directory (not owned: must outlive this).
  explicit SideFiles(const std::map<std::string, std::string>& files) : files_(&files) {}

  // What names are relative to: the scene file's directory; empty in memory.
  const std::filesystem::path& directory() const { return directory_; }
  // The path of the file the scene calls `name`: what read() takes and messages show.
  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  bool exists(const std::string& path) const;
  // The bytes at `path`, or nothing when there is no file there (or it cannot be read).
  std::optional<std::string> read(const std::string& path) const;

 private:
  std::filesystem::path directory_;
  const std::map<std::string, std::string>* files_ = nullptr;
};

// The whole of a file on disk, or nothing when it cannot be read.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace radbake::scene

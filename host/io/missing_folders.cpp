#include "io/missing_folders.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace radbake {
namespace fs = std::filesystem;

std::vector<fs::path> make_missing_folders(const fs::path& folder, const fs::path& output) {
  // The chain from the outermost missing ancestor down to `folder`.
  std::vector<fs::path> missing;
  std::error_code error;
  for (fs::path p = folder; !p.empty(); p = p.parent_path()) {
    const fs::file_status s = fs::symlink_status(p, error);
    if (fs::is_directory(fs::status(p, error))) break;  // a folder, or a link to one: made already
    if (fs::exists(s) || fs::is_symlink(s)) {
      throw std::runtime_error(
          "cannot make folder " + p.string() + " for " + output.string() + ": " +
          (fs::is_symlink(s) ? "it is a link to nothing or to something other than a folder" : "a file is in its place"));
    }
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;  // the root
  }
  std::vector<fs::path> made;
  for (const fs::path& p : missing) {
    if (::mkdir(p.c_str(), 0777) == 0) {
      made.push_back(p);
      continue;
    }
    const int why = errno;
    if (why == EEXIST && fs::is_directory(p, error)) continue;  // another process made it meanwhile: not ours
    remove_made_folders(made);
    throw std::runtime_error("cannot make folder " + p.string() + " for " + output.string() + ": " + std::strerror(why));
  }
  return made;
}

void remove_made_folders(const std::vector<fs::path>& made) {
  for (auto it = made.rbegin(); it != made.rend(); ++it) {
    std::error_code ignored;
    if (fs::is_empty(*it, ignored)) fs::remove(*it, ignored);
  }
}

}  // namespace radbake

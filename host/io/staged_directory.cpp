#include "io/staged_directory.h"

#include "io/missing_folders.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace radbake {
namespace {

std::runtime_error failure(const std::string& what, const std::filesystem::path& p, int error) {
  return std::runtime_error(what + " " + p.string() + ": " + std::strerror(error));
}

}  // namespace

StagedDirectory::StagedDirectory(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" → "out"
  std::error_code error;
  if (std::filesystem::exists(target_, error) && !std::filesystem::is_directory(target_, error))
    throw std::runtime_error("output " + target_.string() + " exists and is not a folder");
  std::filesystem::path parent = target_.parent_path();
  if (parent.empty()) parent = ".";
  made_folders_ = make_missing_folders(parent, target_);
  std::string name = ".";  // hidden beside the target, and unique (mkdtemp fills the X's)
  name.append(target_.filename().string()).append(".staging-XXXXXX");
  std::string pattern = (parent / name).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    const int why = errno;
    remove_made_folders(made_folders_);
    throw failure("cannot write into", parent, why);
  }
  staging_ = pattern;
}

StagedDirectory::~StagedDirectory() {
  std::error_code ignored;
  if (committed_) return;
  if (!staging_.empty()) std::filesystem::remove_all(staging_, ignored);
  remove_made_folders(made_folders_);  // a failed bake leaves no trace, not even the folders it made
}

void StagedDirectory::commit() {
  if (committed_) return;
  std::error_code error;
  if (!std::filesystem::exists(target_, error)) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0) throw failure("cannot create", target_, errno);
    committed_ = true;
    return;
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
    throw failure("cannot replace", target_, errno);
  committed_ = true;
  std::filesystem::remove_all(staging_, error);  // now the old content; a leftover is only litter
}

}  // namespace radbake

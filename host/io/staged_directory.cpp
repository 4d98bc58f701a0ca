#include "io/staged_directory.h"

#include "io/missing_folders.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace radbake {
namespace {

constexpr const char* kStagingInfix = ".staging-";
constexpr std::size_t kTempChars = 6;  // mkdtemp's XXXXXX

std::runtime_error failure(const std::string& what, const std::filesystem::path& p, int error) {
  return std::runtime_error(what + " " + p.string() + ": " + std::strerror(error));
}

std::filesystem::path parent_of(const std::filesystem::path& target) {
  std::filesystem::path parent = target.parent_path();
  return parent.empty() ? "." : parent;
}

// This process's command line, arguments joined by spaces (for the other bake's refusal).
std::string own_command() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text)
    if (c == '\0' || c == '\n') c = ' ';
  return text.substr(0, 1000);
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

// One "key value" line of the lock file's text, or empty.
std::string field(const std::string& text, const std::string& key) {
  const std::string start = key + " ";
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (text.compare(at, start.size(), start) == 0) return text.substr(at + start.size(), end - at - start.size());
    at = end + 1;
  }
  return "";
}

std::string read_all(int fd) {
  std::string text;
  char buffer[1024];
  ssize_t n;
  off_t at = 0;
  while (text.size() < 4096 && (n = ::pread(fd, buffer, sizeof buffer, at)) > 0) {
    text.append(buffer, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

std::runtime_error held_by_another(const std::filesystem::path& target, const std::string& owner) {
  const std::string pid = field(owner, "pid");
  std::string who = pid.empty() ? "(it has not said who yet)"
                                : "(pid " + pid + ", started " + field(owner, "started") + ": " + field(owner, "command") + ")";
  return std::runtime_error("another bake into " + target.string() + " is running " + who + "; wait for it to end, or stop it");
}

// Opens and locks the folder's lock file without waiting. Returns the descriptor, or -1 with the
// holder's text in `owner` when another writer holds it. A file unlinked by its last owner
// between our open and our lock is not the lock any more: open the path again.
int take_lock(const std::filesystem::path& path, const std::filesystem::path& parent, std::string& owner) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw failure("cannot write into", parent, errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      owner = read_all(fd);
      ::close(fd);
      if (why == EWOULDBLOCK) return -1;
      throw failure("cannot lock", path, why);
    }
    struct stat opened {
    }, named{};
    if (::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
        opened.st_dev == named.st_dev)
      return fd;
    ::close(fd);
  }
  throw std::runtime_error("cannot lock " + path.string() + ": it keeps being replaced");
}

}  // namespace

std::filesystem::path staging_lock_path(const std::filesystem::path& target) {
  std::string name = ".";  // appended, not "." + …: GCC 12's -Wrestrict misfires on that
  name.append(target.filename().string()).append(".lock");
  return parent_of(target) / name;
}

bool is_staging_folder_of(const std::filesystem::path& target, const std::string& name) {
  std::string prefix = ".";
  prefix.append(target.filename().string()).append(kStagingInfix);
  if (name.size() != prefix.size() + kTempChars || name.compare(0, prefix.size(), prefix) != 0) return false;
  for (std::size_t i = prefix.size(); i < name.size(); ++i)
    if (!std::isalnum(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

StagedDirectory::StagedDirectory(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" → "out"
  std::error_code error;
  if (std::filesystem::exists(target_, error) && !std::filesystem::is_directory(target_, error))
    throw std::runtime_error("output " + target_.string() + " exists and is not a folder");
  const std::filesystem::path parent = parent_of(target_);
  made_folders_ = make_missing_folders(parent, target_);
  lock_path_ = staging_lock_path(target_);
  try {
    std::string owner;
    lock_fd_ = take_lock(lock_path_, parent, owner);
    if (lock_fd_ < 0) throw held_by_another(target_, owner);
  } catch (...) {
    remove_made_folders(made_folders_);
    throw;
  }

  // Ours now: every staging folder of target_ is a killed bake's.
  for (const auto& entry : std::filesystem::directory_iterator(parent, error)) {
    if (!is_staging_folder_of(target_, entry.path().filename().string())) continue;
    std::error_code ignored;
    if (std::filesystem::remove_all(entry.path(), ignored) != static_cast<std::uintmax_t>(-1)) ++reclaimed_;
  }

  std::string name = ".";  // hidden beside the target, and unique (mkdtemp fills the X's)
  name.append(target_.filename().string()).append(kStagingInfix).append(kTempChars, 'X');
  std::string pattern = (parent / name).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    const int why = errno;
    release_lock();
    remove_made_folders(made_folders_);
    throw failure("cannot write into", parent, why);
  }
  staging_ = pattern;
  // Who holds the lock, for a second bake's refusal. Best effort: the flock is the lock.
  const std::string owner = "pid " + std::to_string(::getpid()) + "\nstarted " + utc_now() + "\nstaging " +
                            staging_.filename().string() + "\ncommand " + own_command() + "\n";
  if (::ftruncate(lock_fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(lock_fd_, owner.data(), owner.size(), 0);
  }
}

StagedDirectory::~StagedDirectory() {
  std::error_code ignored;
  if (!committed_ && !staging_.empty()) std::filesystem::remove_all(staging_, ignored);
  release_lock();
  if (!committed_) remove_made_folders(made_folders_);  // a failed bake leaves no trace, not even the folders it made
}

// Unlinked while still held, so a writer that opened it meanwhile sees a stale file and retries.
void StagedDirectory::release_lock() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
  lock_fd_ = -1;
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

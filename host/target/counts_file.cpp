#include "target/counts_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace radbake {

CountsFile::CountsFile() {
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::string pattern = dir + "/radbake-counts-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot make an instruction-counts file in " + dir + ": " + std::strerror(errno));
  ::close(fd);  // QEMU opens it by name (its file chardev truncates it)
  path_ = name.data();
}

CountsFile::~CountsFile() { ::unlink(path_.c_str()); }

ShotCounts CountsFile::read() const {
  std::ifstream in(path_);
  if (!in) throw std::runtime_error(path_ + ": cannot read the instruction counts");
  return parse_shot_counts(in, path_);
}

}  // namespace radbake

#include "scene/side_files.h"

#include <fstream>
#include <iterator>
#include <system_error>

namespace radbake::scene {

std::optional<std::string> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool SideFiles::exists(const std::string& path) const {
  if (files_) return files_->count(path) > 0;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::optional<std::string> SideFiles::read(const std::string& path) const {
  if (!files_) return read_whole_file(path);
  const auto found = files_->find(path);
  if (found == files_->end()) return std::nullopt;
  return found->second;
}

}  // namespace radbake::scene

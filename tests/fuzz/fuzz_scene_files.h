// The scene fuzz targets' files: the input written where load_scene reads it, in a folder of this
// process's own (removed at exit), since the loaders take paths. An input is split at its first
// NUL byte: the scene file before it, the side file after it (the OBJ's scene.mtl, the glTF's
// buffer.bin), so one input varies both and the seeds name those side files.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace radbake::fuzz {

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "radbake-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    static std::filesystem::path made = pattern;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(made, ignored);
    });
    return made;
  }();
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
}

// Writes data[0, first NUL) to `main` and the rest (empty without a NUL) to `side`, both in
// scratch_dir(). Returns main's path.
inline std::filesystem::path write_split(const char* main, const char* side, const std::uint8_t* data, std::size_t size) {
  std::size_t cut = 0;
  while (cut < size && data[cut] != 0) ++cut;
  const std::size_t rest = cut < size ? cut + 1 : size;
  write_file(scratch_dir() / main, data, cut);
  write_file(scratch_dir() / side, data + rest, size - rest);
  return scratch_dir() / main;
}

}  // namespace radbake::fuzz

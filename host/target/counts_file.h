// Where a counting QEMU image's semihosting output goes (QemuOptions::counts_file): a file of its
// own in the temp directory, made unique by mkstemp so two counted runs never share one, and
// removed when this object is destroyed, whatever path the run took out.
#pragma once

#include <string>

#include "target/instruction_counts.h"

namespace radbake {

class CountsFile {
 public:
  // Throws std::runtime_error naming the directory when the file cannot be made.
  CountsFile();
  ~CountsFile();
  CountsFile(const CountsFile&) = delete;
  CountsFile& operator=(const CountsFile&) = delete;

  const std::string& path() const { return path_; }
  // What the image wrote, parsed (parse_shot_counts, its errors naming this file). Read it once
  // QEMU has ended: only then is the file known to be complete.
  ShotCounts read() const;

 private:
  std::string path_;
};

}  // namespace radbake

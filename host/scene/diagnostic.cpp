#include "scene/diagnostic.h"

#include <utility>

namespace radbake::scene {

namespace {

std::string located(const std::string& file, int line) { return line > 0 ? file + ":" + std::to_string(line) : file; }

}  // namespace

const char* to_string(Action action) {
  switch (action) {
    case Action::noted: return "note";
    case Action::warned: return "warning";
    case Action::fixed: return "fixed";
    case Action::dropped: return "dropped";
    case Action::refused: return "refused";
  }
  return "?";
}

std::string to_string(const Diagnostic& diagnostic) {
  return located(diagnostic.file, diagnostic.line) + ": " + to_string(diagnostic.action) + ": " + diagnostic.message;
}

SceneError::SceneError(std::string file, int line, std::string reason)
    : std::runtime_error(located(file, line) + ": " + reason), file_(std::move(file)), line_(line), reason_(std::move(reason)) {}

}  // namespace radbake::scene

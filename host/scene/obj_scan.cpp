#include "scene/obj_scan.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "scene/diagnostic.h"

namespace radbake::scene {

namespace {

// Whitespace-separated tokens, a token starting with '#' ending the line.
std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    if (token[0] == '#') break;
    tokens.push_back(token);
  }
  return tokens;
}

std::string rest_after_keyword(const std::string& line) {
  const auto start = line.find_first_not_of(" \t");
  auto pos = line.find_first_of(" \t", start);
  if (pos == std::string::npos) return {};
  pos = line.find_first_not_of(" \t", pos);
  if (pos == std::string::npos) return {};
  auto end = line.find_last_not_of(" \t\r");
  return line.substr(pos, end - pos + 1);
}

std::vector<std::string> lines_of(std::istream& text) {
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(text, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

ObjScan scan_obj(const std::string& file, std::istream& text) {
  const std::vector<std::string> lines = lines_of(text);
  // Absolute indices may point forward (tinyobjloader allows it), so they are checked against the
  // file's total; relative ones only ever count back from where they stand.
  int total_vertices = 0;
  for (const std::string& line : lines) {
    const auto tokens = tokens_of(line);
    if (!tokens.empty() && tokens[0] == "v") ++total_vertices;
  }

  ObjScan scan;
  scan.sections.push_back({});
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_number = static_cast<int>(i) + 1;
    const auto tokens = tokens_of(lines[i]);
    if (tokens.empty()) continue;
    const std::string& keyword = tokens[0];
    if (keyword == "v") {
      if (tokens.size() < 4) {
        throw SceneError(file, line_number, "a vertex needs 3 coordinates; this one has " + std::to_string(tokens.size() - 1));
      }
      for (std::size_t k = 1; k <= 3; ++k) {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(tokens[k].c_str(), &end);
        if (end != tokens[k].c_str() + tokens[k].size()) {
          throw SceneError(file, line_number, "vertex coordinate '" + tokens[k] + "' is not a number");
        }
        if (!std::isfinite(value)) {
          throw SceneError(file, line_number, "vertex coordinate '" + tokens[k] + "' is not a finite number");
        }
      }
      scan.vertex_section.push_back(static_cast<int>(scan.sections.size()) - 1);
      ++scan.vertex_count;
    } else if (keyword == "f") {
      const std::size_t count = tokens.size() - 1;
      if (count < 3) {
        throw SceneError(file, line_number, "a face needs at least 3 vertices; this one has " + std::to_string(count));
      }
      std::vector<int> resolved;
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string index_text = tokens[k].substr(0, tokens[k].find('/'));
        char* end = nullptr;
        errno = 0;
        const long index = std::strtol(index_text.c_str(), &end, 10);
        if (index_text.empty() || end != index_text.c_str() + index_text.size() || errno == ERANGE || index == 0) {
          throw SceneError(file, line_number, "vertex reference '" + tokens[k] + "' is not a valid index");
        }
        if (index < 0) {
          const long target = scan.vertex_count + index;
          if (target < 0) {
            throw SceneError(file, line_number,
                             "relative vertex index " + std::to_string(index) + " points before the first vertex (" +
                                 std::to_string(scan.vertex_count) + " defined before this line)");
          }
          resolved.push_back(static_cast<int>(target));
        } else {
          if (index > total_vertices) {
            throw SceneError(file, line_number,
                             "vertex index " + std::to_string(index) + " is out of range (the file has " +
                                 std::to_string(total_vertices) + " vertices)");
          }
          resolved.push_back(static_cast<int>(index - 1));
        }
      }
      scan.face_lines.push_back(line_number);
      scan.face_vertices.push_back(std::move(resolved));
    } else if (keyword == "o" || keyword == "g") {
      scan.sections.push_back({rest_after_keyword(lines[i]), line_number});
    } else if (keyword == "mtllib") {
      for (std::size_t k = 1; k < tokens.size(); ++k) scan.material_libraries.push_back({tokens[k], line_number});
    } else if (keyword == "usemtl") {
      scan.first_usemtl_line.emplace(rest_after_keyword(lines[i]), line_number);
    } else if (keyword == "l" || keyword == "p") {
      if (scan.ignored_statements++ == 0) scan.first_ignored_line = line_number;
    }
  }
  return scan;
}

std::map<std::string, int> scan_mtl_definitions(std::istream& text) {
  std::map<std::string, int> definitions;
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto tokens = tokens_of(lines[i]);
    if (tokens.size() >= 2 && tokens[0] == "newmtl") definitions.emplace(rest_after_keyword(lines[i]), static_cast<int>(i) + 1);
  }
  return definitions;
}

}  // namespace radbake::scene

// A scan of OBJ text for what tinyobjloader does not report: the line of every face, faces with
// fewer than 3 vertices (it drops them with a warning that names no line), vertex indices out of
// range (it passes relative ones through unresolved and only warns about absolute ones), and
// coordinates that are not finite (it reads "nan" and "inf" as 0). Also which object each vertex
// belongs to, so vertices no face uses can be reported by object. Internal to radbake_scene.
#pragma once

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace radbake::scene {

struct ObjScan {
  struct Section {
    std::string name;  // the `o` or `g` name; empty before the first one
    int line = 0;
  };
  struct Reference {
    std::string name;
    int line = 0;
  };

  int vertex_count = 0;
  std::vector<int> face_lines;                  // [face in file order] → its `f` line
  std::vector<std::vector<int>> face_vertices;  // [face] → 0-based vertex indices, resolved
  std::vector<int> vertex_section;              // [vertex] → index into sections
  std::vector<Section> sections;
  std::vector<Reference> material_libraries;     // `mtllib` names, each with its line
  std::map<std::string, int> first_usemtl_line;  // material name → first `usemtl` naming it
  int ignored_statements = 0;                    // `l` and `p`: not surfaces
  int first_ignored_line = 0;
};

// Throws SceneError("file:line: reason") at the first malformed face or vertex.
ObjScan scan_obj(const std::string& file, std::istream& text);

// `newmtl` name → its line in an MTL file.
std::map<std::string, int> scan_mtl_definitions(std::istream& text);

}  // namespace radbake::scene

// The furnished rooms' references (scenes/*.reference.json, issue 16): each reference mesh that
// scenes/make_rooms.py --reference K wrote (every face already cut along its contacts into cells),
// solved in double precision with the bench's own path (bench/double_solve.h: the bake's load,
// mesh and form-factor stages, then a reference solver), with a patch size larger than every cell
// so the mesher keeps the cells as they are. Its per-surface means at each level go to the file;
// the last level is the reference, the change from the one before it says how converged it is.
// scripts/room-reference runs it for every room (minutes: not a test).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/double_solve.h"
#include "bench/surface_means.h"

int main(int argc, char** argv) {
  using namespace radbake;
  CLI::App app("Solve a room's reference meshes in double precision and write their per-surface means");
  std::string out, scene, command;
  std::vector<std::string> meshes;
  std::vector<int> levels;
  FormFactorMethod method;
  method.name = "high";
  method.samples = 16;
  std::string solver = "gauss-seidel";
  double tolerance = 1e-12;
  app.add_option("--out", out, "The reference file (JSON)")->required();
  app.add_option("--scene", scene, "The scene the reference is for, as the file names it (scenes/long-room.obj)")->required();
  app.add_option("--command", command, "What regenerates the file, recorded in it")->required();
  std::string level_list;
  app.add_option("--levels", level_list, "K of each mesh, coarse to fine, comma-separated (4,8)")->required();
  app.add_option("--samples", method.samples, "Visibility samples per patch of a pair (high method)");
  app.add_option("meshes", meshes, "The reference meshes, coarse to fine (make_rooms.py --reference K)")->required();
  CLI11_PARSE(app, argc, argv);
  for (std::size_t at = 0; at <= level_list.size();) {
    const std::size_t comma = std::min(level_list.find(',', at), level_list.size());
    levels.push_back(std::atoi(level_list.substr(at, comma - at).c_str()));
    at = comma + 1;
  }
  if (levels.size() != meshes.size()) {
    std::fprintf(stderr, "radbake_room_reference: %zu levels for %zu meshes\n", levels.size(), meshes.size());
    return 2;
  }
  try {
    bench::RoomReference r;
    r.scene = scene;
    r.command = command;
    r.method = "form factors " + method.name + " at " + std::to_string(method.samples) + " samples, " + solver +
               " to a relative residual of 1e-12, double precision";
    r.levels = levels;
    for (const std::string& mesh : meshes) {
      // Larger than any cell: the mesher cuts an edge into ceil(length / size) pieces, so one.
      const double keep_cells = 2 * bench::scene_extent(mesh);
      const bench::DoubleSolve d = bench::solve_in_double(mesh, {keep_cells, method, solver, tolerance});
      std::fprintf(stderr, "%s: %zu patches, form factors %.1f s, solve %.1f s\n", mesh.c_str(), d.field.size(),
                   d.seconds.form_factors, d.seconds.solve);
      r.patches.push_back(static_cast<int>(d.field.size()));
      r.means.push_back(bench::surface_means(d.field, bench::surface_names(d.scene)));
    }
    bench::write_room_reference(out, r);
    std::printf("wrote %s\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "radbake_room_reference: %s\n", e.what());
    return 1;
  }
  return 0;
}

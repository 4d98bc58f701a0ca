// The emulator reached over each of its links, for benchmarks: pipes (the default), a
// pseudo-terminal (as a UART board would be) and TCP on loopback; and the occluded scene the
// link's byte counts are measured on.
#pragma once

#include <filesystem>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bake/solve_problem.h"
#include "formfactor/from_mesh.h"
#include "formfactor/raycast/raycast.h"
#include "problem/radiosity_problem.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"

#include "target/emulator_transport.h"
#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"

namespace radbake::bench {

enum class EmulatorLink { pipe = 0, pty = 1, tcp = 2 };
inline constexpr int kEmulatorLinkCount = 3;

inline const char* emulator_link_name(EmulatorLink link) {
  switch (link) {
    case EmulatorLink::pipe: return "pipe";
    case EmulatorLink::pty: return "pty";
    case EmulatorLink::tcp: return "tcp";
  }
  return "?";
}

class ConnectedEmulator {
 public:
  ConnectedEmulator(EmulatorLink link, std::vector<std::string> args) {
    if (link == EmulatorLink::pipe) {
      transport_ = std::make_unique<EmulatorTransport>(std::move(args));
      return;
    }
    announced_ = std::make_unique<AnnouncedEmulator>(link == EmulatorLink::pty ? "pty" : "tcp:0", std::move(args));
    if (link == EmulatorLink::pty) transport_ = std::make_unique<SerialTransport>(SerialTarget{announced_->where()});
    else
      transport_ = std::make_unique<TcpTransport>(
          TcpTarget{"127.0.0.1", static_cast<std::uint16_t>(std::stoi(announced_->where()))});
  }
  Transport& transport() { return *transport_; }

 private:
  std::unique_ptr<AnnouncedEmulator> announced_;  // declared first: destroyed after the transport
  std::unique_ptr<Transport> transport_;
};

// The project's Cornell box with its blocks (scenes/cornell-box.obj, millimetres), meshed at
// `patch_size` and ray cast at 4 samples a pair: RGB materials from its MTL, about half of its
// factors 0 (coplanar and hidden pairs). Every patch is kept, also those under the blocks that see
// nothing (the bake culls them; the link's figures only need the matrix).
inline RadiosityProblem cornell_box_problem(double patch_size) {
  const auto path = std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes" / "cornell-box.obj";
  const scene::Scene s = scene::load_scene(path).scene;
  const scene::PatchMesh mesh = scene::mesh_scene(s, {patch_size});
  formfactor::RaycastOptions options;
  options.samples_per_pair = 4;
  const FormFactorMatrix f = formfactor::raycast_form_factors(form_factor_scene(mesh), options);
  std::vector<int> every_patch(mesh.patches.size());
  std::iota(every_patch.begin(), every_patch.end(), 0);
  return bake::solve_problem(s, mesh, f, every_patch);
}

}  // namespace radbake::bench

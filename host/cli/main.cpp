#include <cstdio>
#include <exception>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"radbake: bakes diffuse global illumination (radiosity) with the solve on a small board"};
  app.require_subcommand(1);
  radbake::cli::add_demo_command(app);
  radbake::cli::add_devices_command(app);
  radbake::cli::add_scene_command(app);
  radbake::cli::add_formfactors_command(app);
  radbake::cli::add_bake_command(app);
  radbake::cli::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : radbake::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "radbake: %s\n", e.what());
    return radbake::cli::kExitFailure;
  }
  return 0;
}

#include <cstdio>
#include <exception>

#include "commands.h"
#include "io/interruption.h"

int main(int argc, char** argv) {
  // SIGTERM, SIGINT, SIGHUP: the children are killed at once, the work unwinds (the staging
  // folder goes, the output stays as it was) and radbake ends by the same signal.
  radbake::install_stop_handlers();
  CLI::App app{"radbake: bakes diffuse global illumination (radiosity) with the solve on a small board"};
  app.require_subcommand(1);
  radbake::cli::add_demo_command(app);
  radbake::cli::add_devices_command(app);
  radbake::cli::add_scene_command(app);
  radbake::cli::add_formfactors_command(app);
  radbake::cli::add_bake_command(app);
  radbake::cli::add_bench_command(app);
  radbake::cli::add_flash_command(app);
  int code = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    code = app.exit(e) == 0 ? 0 : radbake::cli::kExitUsage;
  } catch (const std::exception& e) {
    // What a killed child's closed link says is not the news: the signal is.
    if (const int s = radbake::stop_signal()) std::fprintf(stderr, "radbake: stopped by %s\n", radbake::signal_name(s));
    else std::fprintf(stderr, "radbake: %s\n", e.what());
    code = radbake::cli::kExitFailure;
  }
  if (const int s = radbake::stop_signal()) radbake::reraise(s);  // even after a finished bake: the caller asked for a stop
  return code;
}

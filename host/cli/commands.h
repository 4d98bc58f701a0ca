// The CLI's commands, one per file: each adds its subcommand, options and action to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace radbake::cli {

// Exit codes: 0 success, 1 the work failed (a solve refused, a target error), 2 bad usage.
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

void add_demo_command(CLI::App& app);
void add_devices_command(CLI::App& app);
void add_scene_command(CLI::App& app);
void add_formfactors_command(CLI::App& app);
void add_bake_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_flash_command(CLI::App& app);

}  // namespace radbake::cli

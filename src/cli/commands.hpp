#pragma once
// Each subcommand of the dustagg executable registers itself on the CLI11 app
// from its own file (cmd_<name>.cpp).
#include <CLI/CLI.hpp>

namespace dustagg::cli {

void add_pair_command(CLI::App& app);
void add_metrics_command(CLI::App& app);
void add_grow_command(CLI::App& app);
void add_library_command(CLI::App& app);

}  // namespace dustagg::cli

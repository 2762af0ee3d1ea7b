#include "cli/commands.hpp"

namespace dustagg::cli {
void add_pair_command(CLI::App& app) { app.add_subcommand("pair", "two-sphere collision experiment (not yet built)"); }
}  // namespace dustagg::cli

// Placeholder registration; the metrics module replaces this file.
#include "cli/commands.hpp"

namespace dustagg::cli {
void add_metrics_command(CLI::App& app) { app.add_subcommand("metrics", "structure metrics of aggregate files (not yet built)"); }
}  // namespace dustagg::cli

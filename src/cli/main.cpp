// dustagg: grow cosmic dust aggregates by sequential collisions (soft-sphere
// DEM) and measure their structure.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/growth_run.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dustagg: soft-sphere DEM growth and structure of cosmic dust aggregates"};
  app.set_version_flag("--version", std::string("dustagg ") + dustagg::version);
  app.require_subcommand(1);
  dustagg::cli::add_grow_command(app);
  dustagg::cli::add_library_command(app);
  dustagg::cli::add_pair_command(app);
  dustagg::cli::add_metrics_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line is a configuration error (2)
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const dustagg::cli::GrowthStopped& e) {
    std::fprintf(stderr, "dustagg: %s\n", e.what());
    return 3;
  } catch (const dustagg::ConfigError& e) {
    std::fprintf(stderr, "dustagg: configuration error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dustagg: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

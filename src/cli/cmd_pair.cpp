// `dustagg pair`: the two-sphere experiment, for calibrating the contact model
// and checking the physics from outside. Prints one JSON object.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "experiments/pair_collision.hpp"
#include "io/config.hpp"
#include "io/json_util.hpp"
#include "io/read_engine_config.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::cli {
namespace {

struct PairOptions {
  std::string config_file;
  std::vector<std::string> sets;
  double r1 = 1e-5, r2 = 1e-5;
  std::optional<double> speed, temperature, gap, max_time;  // unset: the defaults below
  double b = 0.0;
  bool no_cohesion = false, no_friction = false;
};

// The options' own checks, naming the option (the experiment's validate()
// would name its fields).
void validate(const PairOptions& o) {
  auto positive = [](const char* option, double v, const char* unit) {
    if (!(v > 0.0) || !std::isfinite(v)) throw ConfigError(option, number_text(v), std::string("must be > 0 ") + unit);
  };
  positive("--r1", o.r1, "[cm]");
  positive("--r2", o.r2, "[cm]");
  if (o.speed) positive("--speed", *o.speed, "[cm/s]");
  if (o.temperature) positive("--temperature", *o.temperature, "[K]");
  if (o.speed && o.temperature)
    throw ConfigError("--speed", number_text(*o.speed), "give either --speed or --temperature, not both");
  if (o.max_time) positive("--max-time", *o.max_time, "[s]");
  if (o.gap && (!(*o.gap >= 0.0) || !std::isfinite(*o.gap)))
    throw ConfigError("--gap", number_text(*o.gap), "must be >= 0 [cm]");
  if (!(o.b >= 0.0) || !(o.b < o.r1 + o.r2))
    throw ConfigError("--b", number_text(o.b), "must be in [0, r1 + r2) [cm], so that the spheres meet");
}

void run(const PairOptions& o) {
  Config cfg = o.config_file.empty() ? Config{} : Config::from_file(o.config_file);
  for (const auto& s : o.sets) cfg.set(s);
  if (o.no_cohesion) cfg.set("contact.cohesion=false");
  if (o.no_friction) {
    cfg.set("contact.sliding=false");
    cfg.set("contact.rolling=false");
  }
  if (!cfg.has("engine.pair_search")) cfg.set("engine.pair_search=\"exact\"");
  PairSetup setup;
  setup.engine = read_engine_config(cfg);
  cfg.reject_unknown();
  validate(o);
  setup.r1 = o.r1;
  setup.r2 = o.r2;
  setup.impact_parameter = o.b;
  setup.initial_gap = o.gap.value_or(-1.0);    // < 0: the smaller radius
  setup.max_time = o.max_time.value_or(-1.0);  // < 0: automatic
  if (o.temperature) {
    // mean relative speed of two Maxwellian particles: sqrt(8 k T / (pi mu))
    const double m1 = sphere_mass(o.r1, setup.engine.density), m2 = sphere_mass(o.r2, setup.engine.density);
    const double mu = m1 * m2 / (m1 + m2);
    setup.speed = std::sqrt(8.0 * constants::k_boltzmann * *o.temperature / (constants::pi * mu));
  } else {
    setup.speed = o.speed.value_or(6.1);
  }

  const PairResult r = run_pair_collision(setup);
  nlohmann::ordered_json j;
  j["r1_cm"] = setup.r1;
  j["r2_cm"] = setup.r2;
  j["impact_parameter_cm"] = setup.impact_parameter;
  j["outcome"] = to_string(r.outcome);
  j["restitution"] = json_number(r.restitution);
  j["impact_normal_speed_cm_s"] = r.impact_normal_speed;
  j["speed_cm_s"] = setup.speed;
  j["final_overlap_cm"] = r.final_overlap;
  j["max_overlap_cm"] = r.max_overlap;
  j["simulated_time_s"] = r.simulated_time;
  j["steps"] = r.steps;
  j["contacts_made"] = r.contacts_made;
  j["dt_s"] = r.dt;
  j["k_in_g_s2"] = r.k_in;
  j["energy_initial_erg"] = r.energy_initial;
  j["energy_final_erg"] = r.energy_final;
  j["config"] = to_json(cfg.resolved());
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

void add_pair_command(CLI::App& app) {
  auto opts = std::make_shared<PairOptions>();
  auto* sub = app.add_subcommand("pair", "two-sphere collision experiment; prints JSON");
  sub->add_option("--r1", opts->r1, "radius of sphere 1 [cm]")->capture_default_str();
  sub->add_option("--r2", opts->r2, "radius of sphere 2 [cm]")->capture_default_str();
  sub->add_option("--speed", opts->speed, "relative speed [cm/s] (default 6.1)");
  sub->add_option("--temperature", opts->temperature,
                  "use the mean thermal relative speed sqrt(8kT/(pi mu)) at this temperature [K]");
  sub->add_option("--b,--impact-parameter", opts->b, "impact parameter [cm]")->capture_default_str();
  sub->add_option("--gap", opts->gap, "initial surface gap [cm] (default: the smaller radius)");
  sub->add_option("--max-time", opts->max_time, "simulated time limit [s] (default 5 gap/speed + 1e-5)");
  sub->add_flag("--no-cohesion", opts->no_cohesion, "switch van der Waals attraction off");
  sub->add_flag("--no-friction", opts->no_friction, "switch sliding and rolling friction off");
  sub->add_option("--config", opts->config_file, "TOML file with [material], [contact], [stiffness], [engine]");
  sub->add_option("--set", opts->sets, "override a configuration key, e.g. --set contact.mu_s=0.2");
  sub->callback([opts] { run(*opts); });
}

}  // namespace dustagg::cli

#include "io/read_engine_config.hpp"

#include "core/error.hpp"

namespace dustagg {

EngineConfig read_engine_config(Config& cfg) {
  EngineConfig e;
  e.density = cfg.number("material.density", e.density);
  ContactParams& c = e.contact;
  c.hamaker = cfg.number("contact.hamaker", c.hamaker);
  c.h_min = cfg.number("contact.h_min", c.h_min);
  c.k_out_over_k_in = cfg.number("contact.k_out_over_k_in", c.k_out_over_k_in);
  c.mu_s = cfg.number("contact.mu_s", c.mu_s);
  c.mu_r = cfg.number("contact.mu_r", c.mu_r);
  c.cohesion = cfg.boolean("contact.cohesion", c.cohesion);
  c.sliding = cfg.boolean("contact.sliding", c.sliding);
  c.rolling = cfg.boolean("contact.rolling", c.rolling);
  const std::string law = cfg.string("contact.sliding_law", "kinetic");
  if (law == "spring") c.sliding_law = SlidingLaw::spring;
  else if (law != "kinetic")
    throw ConfigError("contact.sliding_law", "\"" + law + "\"", "allowed: \"kinetic\" (the paper's), \"spring\"");
  e.fixed_k_in = cfg.optional_number("contact.k_in");
  e.stiffness.kappa = cfg.number("stiffness.kappa", e.stiffness.kappa);
  e.stiffness.dmax = cfg.number("stiffness.dmax", e.stiffness.dmax);
  e.stiffness.v_floor = cfg.number("stiffness.v_floor", e.stiffness.v_floor);
  e.c = cfg.number("engine.c", e.c);
  const std::string search = cfg.string("engine.pair_search", "cutoff");
  if (search == "exact") e.exact_pairs = true;
  else if (search != "cutoff")
    throw ConfigError("engine.pair_search", "\"" + search + "\"", "allowed: \"cutoff\", \"exact\"");
  e.cutoff_gap = cfg.number("engine.cutoff_gap", e.cutoff_gap);
  e.skin = cfg.number("engine.skin", e.skin);
  e.far_gap = cfg.number("engine.far_gap", e.far_gap);
  e.far_refresh = cfg.number("engine.far_refresh", e.far_refresh);
  validate(e);
  return e;
}

}  // namespace dustagg

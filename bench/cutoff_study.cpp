// Force error of the vdW cutoff against the exact all-pairs sum, on compact
// and porous aggregates of several sizes. Not a test: a study whose result
// chose the default engine.cutoff_gap. Writes a Markdown table to stdout.
//
//   build/release/bench/cutoff_study > results/cutoff_study.md
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "experiments/test_aggregates.hpp"
#include "integrator/engine_config.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"
#include "core/rng.hpp"
#include "physics/van_der_waals.hpp"

using namespace dustagg;

namespace {
struct Errors {
  double vs_r0 = 0.0;   // max_i |dF_i| / F_vdw(h_min; r0, r0)
  double vs_own = 0.0;  // max_i |dF_i| / F_vdw(h_min; r_i, r_i)
};

Errors cutoff_error(SphereStore s, const ContactParams& p, double gap_cutoff, double r0) {
  AllPairs all;
  all.update(s);
  compute_pair_forces(s, p, no_cutoff, all);
  const std::vector<Vec3> exact = s.force;
  VerletList list(gap_cutoff, 0.5 * s.max_radius());
  list.build(s);
  compute_pair_forces(s, p, gap_cutoff, list);
  Errors e;
  const double f0 = vdw::force(p.h_min, r0, r0, p.hamaker);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double df = norm(s.force[i] - exact[i]);
    e.vs_r0 = std::max(e.vs_r0, df / f0);
    e.vs_own = std::max(e.vs_own, df / vdw::force(p.h_min, s.radius[i], s.radius[i], p.hamaker));
  }
  return e;
}
}  // namespace

// Error of holding the far pairs' forces (engine.far_gap / engine.far_refresh):
// forces with far pairs computed at the configuration before a displacement
// of every sphere by `move` in a random direction (the largest motion before
// a refresh is due), against all pairs computed after it, same cutoff.
double hold_error(SphereStore s, const ContactParams& p, double gap_cutoff, double near_gap, double move, double r0) {
  const double r_ref = reference_radius(s);
  VerletList list(gap_cutoff, 0.5 * r_ref, near_gap);
  list.build(s);
  PairForces held;
  held.compute(s, p, gap_cutoff, list, true);  // far forces at the start
  Rng rng({99});
  for (auto& x : s.pos) {
    const double z = rng.uniform(-1.0, 1.0), phi = 6.283185307179586 * rng.uniform();
    const double q = std::sqrt(1.0 - z * z);
    x += Vec3{q * std::cos(phi), q * std::sin(phi), z} * move;
  }
  held.compute(s, p, gap_cutoff, list, false);
  const std::vector<Vec3> f_held = s.force;
  PairForces fresh;
  fresh.compute(s, p, gap_cutoff, list, true);
  const double f0 = vdw::force(p.h_min, r0, r0, p.hamaker);
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) worst = std::max(worst, norm(s.force[i] - f_held[i]) / f0);
  return worst;
}

int main() {
  ContactParams p;
  const double r0 = 1e-5, rho = 2.25;
  MonomerRadii lognormal;  // paper: sigma 0.2, r0 0.1 um
  const std::vector<double> cutoffs = {2, 3, 4, 5, 6, 7, 8, 9, 10, 12};
  std::printf("# vdW cutoff study\n\n");
  std::printf("Largest error of any sphere's net force, cutoff (Verlet list) against the exact all-pairs sum,\n"
              "in units of the contact cohesion F_vdw(h_min) of two r0 = 0.1 um spheres (first number) and of\n"
              "two spheres of that sphere's own radius (second number). Cutoff = surface gap in units of\n"
              "r_ref = <r^3>^(1/3) of the spheres present. Compact: fcc ball of equal spheres (filling ~0.6); porous: ballistic\n"
              "particle-cluster aggregate, lognormal radii (sigma 0.2), 3 seeds (worst shown).\n\n");
  std::printf("| aggregate | N |");
  for (double c : cutoffs) std::printf(" %g |", c);
  std::printf("\n|---|---|");
  for (std::size_t k = 0; k < cutoffs.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (int kind = 0; kind < 2; ++kind) {
    for (std::size_t n : {30, 300, 1800, 5000}) {
      std::printf("| %s | %zu |", kind == 0 ? "compact fcc" : "porous BPCA", n);
      for (double c : cutoffs) {
        Errors worst;
        for (std::uint64_t seed = 1; seed <= (kind == 0 ? 1u : 3u); ++seed) {
          SphereStore s = kind == 0 ? compact_fcc_aggregate(n, r0, rho) : porous_ballistic_aggregate(n, lognormal, rho, seed);
          const Errors e = cutoff_error(s, p, c * reference_radius(s), r0);
          worst.vs_r0 = std::max(worst.vs_r0, e.vs_r0);
          worst.vs_own = std::max(worst.vs_own, e.vs_own);
        }
        std::printf(" %.1e / %.1e |", worst.vs_r0, worst.vs_own);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  std::printf("\n# Far-force hold\n\n");
  std::printf("Largest error of any sphere's net force when the far pairs' forces (surface gap beyond far_gap\n"
              "+ skin at the list build) are held while every sphere moves by far_refresh (the most it can\n"
              "move before a refresh), against recomputing every pair; units of F_vdw(h_min; r0, r0); default\n"
              "cutoff 9 r_ref, skin 0.5 r_ref. Rows: far_gap [r_ref]; columns: far_refresh [r_ref].\n"
              "Defaults: far_gap 1.5, far_refresh 3e-4.\n\n");
  const std::vector<double> moves = {1e-4, 3e-4, 1e-3, 1e-2};
  for (int kind = 0; kind < 2; ++kind) {
    for (std::size_t n : {300, 1800}) {
      SphereStore s = kind == 0 ? compact_fcc_aggregate(n, r0, rho) : porous_ballistic_aggregate(n, lognormal, rho, 1);
      const double rr = reference_radius(s);
      std::printf("%s N = %zu\n\n| far_gap |", kind == 0 ? "compact fcc" : "porous BPCA", n);
      for (double m : moves) std::printf(" %g |", m);
      std::printf("\n|---|---|---|---|---|\n");
      for (double g : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0}) {
        std::printf("| %g |", g);
        for (double m : moves) std::printf(" %.1e |", hold_error(s, p, 9.0 * rr, g * rr, m * rr, r0));
        std::printf("\n");
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return 0;
}

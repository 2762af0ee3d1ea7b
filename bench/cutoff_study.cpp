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
#include "physics/van_der_waals.hpp"

using namespace dustagg;

namespace {
struct Errors {
  double vs_r0 = 0.0;   // max_i |dF_i| / F_vdw(h_min; r0, r0)
  double vs_own = 0.0;  // max_i |dF_i| / F_vdw(h_min; r_i, r_i)
};

Errors cutoff_error(SphereStore s, const ContactParams& p, double gap_cutoff, double r0) {
  compute_pair_forces(s, p, no_cutoff, AllPairs{});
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
  return 0;
}

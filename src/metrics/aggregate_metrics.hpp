#pragma once
// All structure metrics of one aggregate (SPEC section 7) in one struct, and
// the single named table from which table/CSV/JSON output and metadata are
// written (column names live only in metrics_table()).
//
// Units: lengths in the input's unit ([cm] in dustagg's own files), mass [g]
// when lengths are [cm] and density is [g/cm^3]; every porosity, ratio and
// dimension is dimensionless and independent of the density.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec3.hpp"
#include "metrics/cross_section.hpp"
#include "metrics/inertia.hpp"

namespace dustagg::metrics {

struct MetricsOptions {
  InertiaConvention convention = InertiaConvention::solid;
  double density = 2.25;  // material density [g/cm^3] (only the mass and I_k depend on it)
  int cross_section_directions = kDefaultCrossSectionDirections;
  bool cross_section = true;      // false: <A>, R_gcs, P_gcs are NaN (no warning)
  bool fractal_dimension = true;  // false: both D_f are NaN (no warning)
};

struct StructureMetrics {
  std::size_t n_spheres = 0;
  double a_eff = 0.0;                 // (sum r^3)^(1/3) [cm]
  double mass = 0.0;                  // [g]
  Vec3 centre_of_mass;                // [cm]
  std::array<double, 3> moments{};    // I1 >= I2 >= I3 [g cm^2]
  std::array<double, 3> alpha{};      // I_k / (0.4 M a_eff^2)
  double a = 0.0, b = 0.0, c = 0.0;   // equivalent-ellipsoid semi-axes [cm]
  double b_over_a = 0.0, c_over_a = 0.0;
  double P_abc = 0.0;
  double R_g = 0.0;                   // radius of gyration [cm]
  double R_KBM = 0.0;                 // [cm]
  double P_KBM = 0.0;
  double mean_area = 0.0;             // <A> [cm^2]
  double R_gcs = 0.0;                 // [cm]
  double P_gcs = 0.0;
  double D_f_box = 0.0;               // box counting
  double D_f_mass_radius = 0.0;       // mass-radius relation
  double asymmetry = 0.0;             // A
  double stretch = 0.0;               // S
  double coordination = 0.0;          // mean number of contacts per sphere
  double draine_threshold = 0.0;      // 1 + 0.49 / (1 - P_abc)^(4/3)
  double draine_margin = 0.0;         // A - threshold
  bool draine_satisfied = false;      // margin >= 0
  std::vector<std::string> warnings;  // why a value is NaN, one line each
};

// Throws std::invalid_argument for empty or inconsistent input, radii not
// finite and > 0, non-finite positions, density not > 0, or fewer than one
// cross-section direction.
StructureMetrics compute_metrics(const std::vector<Vec3>& x, const std::vector<double>& r,
                                 const MetricsOptions& options = {});

enum class MetricKind { integer, real, boolean };

struct NamedMetric {
  std::string_view name;         // column name (identifier-safe)
  double value;                  // NaN where undefined; booleans 0/1
  MetricKind kind;
  std::string_view unit;         // "" for dimensionless
  std::string_view description;
};

// Every value of StructureMetrics, in output order.
std::vector<NamedMetric> metrics_table(const StructureMetrics& m);

}  // namespace dustagg::metrics

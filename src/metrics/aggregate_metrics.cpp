#include "metrics/aggregate_metrics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"
#include "metrics/coordination.hpp"
#include "metrics/ellipsoid.hpp"
#include "metrics/fractal_dimension.hpp"
#include "metrics/gyration.hpp"
#include "metrics/shape.hpp"

namespace dustagg::metrics {

StructureMetrics compute_metrics(const std::vector<Vec3>& x, const std::vector<double>& r,
                                 const MetricsOptions& options) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (options.cross_section && options.cross_section_directions < 1)
    throw std::invalid_argument("metrics: cross_section_directions must be >= 1");
  StructureMetrics m;
  const MassProperties mp = mass_properties(x, r, options.density, options.convention);
  m.n_spheres = x.size();
  m.a_eff = mp.a_eff;
  m.mass = mp.mass;
  m.centre_of_mass = mp.centre_of_mass;
  m.moments = mp.moments;
  m.alpha = mp.alpha;

  const EquivalentEllipsoid e = equivalent_ellipsoid(mp.alpha, mp.a_eff, m.warnings);
  m.a = e.a;
  m.b = e.b;
  m.c = e.c;
  m.b_over_a = e.b_over_a;
  m.c_over_a = e.c_over_a;
  m.P_abc = e.porosity;

  const GyrationPorosity g = gyration_porosity(mp.alpha, mp.a_eff, m.warnings);
  m.R_g = g.R_g;
  m.R_KBM = g.R_KBM;
  m.P_KBM = g.P_KBM;

  // Geometric quantities are computed in the principal frame, so that the
  // fixed direction set and box grids turn with the aggregate.
  const std::vector<Vec3> xp = to_principal_frame(x, mp);
  if (options.cross_section) {
    m.mean_area = mean_projected_area(xp, r, options.cross_section_directions);
    m.R_gcs = std::sqrt(m.mean_area / constants::pi);
    const double q = m.a_eff / m.R_gcs;
    m.P_gcs = 1.0 - q * q * q;
  } else {
    m.mean_area = m.R_gcs = m.P_gcs = nan;
  }
  if (options.fractal_dimension) {
    m.D_f_box = box_counting_dimension(xp, r, m.warnings).dimension;
    m.D_f_mass_radius = mass_radius_dimension(xp, r, Vec3{}, m.warnings).dimension;
  } else {
    m.D_f_box = m.D_f_mass_radius = nan;
  }

  m.asymmetry = asymmetry(mp.alpha, m.warnings);
  m.stretch = stretch(mp.alpha, m.warnings);
  const ContactCensus census = contact_census(x, r);
  m.coordination = mean_coordination(census.contacts, x.size());
  if (census.engulfing > 0) {
    std::string w = std::to_string(census.engulfing);
    w += " pair(s) of spheres overlap so far that the centre of one lies inside the other (the first: spheres ";
    w += std::to_string(census.first_i + 1);
    w += " and ";
    w += std::to_string(census.first_j + 1);
    w += ", counting from 1 in the input's order; a row written twice?): each sphere is counted whole, so the "
         "volume, a_eff and the porosities are off (P_abc may be < 0)";
    m.warnings.push_back(std::move(w));
  }
  const DraineConstraint d = draine_constraint(m.asymmetry, m.P_abc);
  m.draine_threshold = d.threshold;
  m.draine_margin = d.margin;
  m.draine_satisfied = d.satisfied;
  return m;
}

std::vector<NamedMetric> metrics_table(const StructureMetrics& m) {
  using K = MetricKind;
  const double draine_flag = std::isnan(m.draine_margin) ? std::numeric_limits<double>::quiet_NaN()
                                                         : (m.draine_satisfied ? 1.0 : 0.0);
  return {
      {"N", static_cast<double>(m.n_spheres), K::integer, "", "number of spheres"},
      {"a_eff", m.a_eff, K::real, "cm", "volume-equivalent radius (sum r^3)^(1/3)"},
      {"mass", m.mass, K::real, "g", "total mass"},
      {"com_x", m.centre_of_mass.x, K::real, "cm", "centre of mass x"},
      {"com_y", m.centre_of_mass.y, K::real, "cm", "centre of mass y"},
      {"com_z", m.centre_of_mass.z, K::real, "cm", "centre of mass z"},
      {"I1", m.moments[0], K::real, "g cm^2", "largest principal moment of inertia"},
      {"I2", m.moments[1], K::real, "g cm^2", "middle principal moment of inertia"},
      {"I3", m.moments[2], K::real, "g cm^2", "smallest principal moment of inertia"},
      {"alpha1", m.alpha[0], K::real, "", "I1 / (0.4 M a_eff^2)"},
      {"alpha2", m.alpha[1], K::real, "", "I2 / (0.4 M a_eff^2)"},
      {"alpha3", m.alpha[2], K::real, "", "I3 / (0.4 M a_eff^2)"},
      {"a", m.a, K::real, "cm", "equivalent-ellipsoid longest semi-axis"},
      {"b", m.b, K::real, "cm", "equivalent-ellipsoid middle semi-axis"},
      {"c", m.c, K::real, "cm", "equivalent-ellipsoid shortest semi-axis"},
      {"b_over_a", m.b_over_a, K::real, "", "axis ratio b/a"},
      {"c_over_a", m.c_over_a, K::real, "", "axis ratio c/a"},
      {"P_abc", m.P_abc, K::real, "", "equivalent-ellipsoid porosity 1 - a_eff^3/(abc)"},
      {"R_g", m.R_g, K::real, "cm", "radius of gyration (of the convention: solid includes each sphere's own 0.6 r^2)"},
      {"R_KBM", m.R_KBM, K::real, "cm", "sqrt(5/3) R_g"},
      {"P_KBM", m.P_KBM, K::real, "", "gyration-radius porosity 1 - (a_eff/R_KBM)^3"},
      {"mean_area", m.mean_area, K::real, "cm^2", "orientation-averaged projected area <A>"},
      {"R_gcs", m.R_gcs, K::real, "cm", "sqrt(<A>/pi)"},
      {"P_gcs", m.P_gcs, K::real, "", "geometric-cross-section porosity 1 - (a_eff/R_gcs)^3"},
      {"D_f_box", m.D_f_box, K::real, "", "fractal dimension by box counting"},
      {"D_f_mass_radius", m.D_f_mass_radius, K::real, "", "fractal dimension from the mass-radius relation"},
      {"A", m.asymmetry, K::real, "", "asymmetry sqrt(alpha1/(alpha2+alpha3-alpha1))"},
      {"S", m.stretch, K::real, "", "stretch alpha2/sqrt(alpha1 alpha3)"},
      {"coordination", m.coordination, K::real, "", "mean coordination number 2 pairs/N"},
      {"draine_threshold", m.draine_threshold, K::real, "", "1 + 0.49/(1 - P_abc)^(4/3)"},
      {"draine_margin", m.draine_margin, K::real, "", "A - draine_threshold"},
      {"draine_satisfied", draine_flag, K::boolean, "", "A >= draine_threshold (1 yes, 0 no)"},
  };
}

}  // namespace dustagg::metrics

#include <gtest/gtest.h>

#include <cmath>

#include "physics/paper_contact.hpp"

using namespace dustagg;

namespace {
constexpr double r0 = 1e-5;

ContactParams params() {
  ContactParams p;
  p.k_in = 1000.0;
  p.k_out_over_k_in = 0.4;
  return p;
}

// i at the origin, j on +x, overlapping by delta.
ContactInput head_on(double ri, double rj, double delta, double d_prev) {
  ContactInput in{};
  in.n = {1, 0, 0};
  in.d = ri + rj - delta;
  in.d2 = in.d * in.d;
  in.d2_prev = d_prev * d_prev;
  in.ri = ri;
  in.rj = rj;
  return in;
}

// A contact in a general orientation, unequal radii (rj = 0.37 ri), receding
// (k_out): i at xi_pos, j at xi_pos + n d. Velocities and spins are the caller's.
const Vec3 oblique_xi{0.1 * r0, -0.2 * r0, 0.3 * r0};
ContactInput oblique(double delta) {
  const double ri = r0, rj = 0.37 * r0;
  ContactInput in{};
  in.n = Vec3{0.3, -0.5, 0.81} / norm(Vec3{0.3, -0.5, 0.81});
  in.d = ri + rj - delta;
  in.d2 = in.d * in.d;
  in.d2_prev = 1.0;
  in.ri = ri;
  in.rj = rj;
  return in;
}
}  // namespace

TEST(PaperContact, HystereticSpringUsesKinOnApproachAndKoutOtherwise) {
  ContactParams p = params();
  p.cohesion = false;
  const double delta = 1e-9;
  auto in = head_on(r0, r0, delta, 2 * r0);  // d < d_prev: approaching
  auto out = paper_contact(p, in);
  EXPECT_DOUBLE_EQ(out.k, p.k_in);
  // delta is recomputed from d = ri + rj - delta, so it carries roundoff ~1e-16 (ri+rj)/delta
  EXPECT_NEAR(out.force_i.x, -0.5 * p.k_in * delta, 1e-10 * p.k_in * delta);  // pushes i away from j
  in.d2_prev = in.d2;  // staying
  out = paper_contact(p, in);
  EXPECT_DOUBLE_EQ(out.k, p.k_out());
  in.d2_prev = (in.d - 1e-12) * (in.d - 1e-12);  // separating
  out = paper_contact(p, in);
  EXPECT_NEAR(out.force_i.x, -0.5 * p.k_out() * delta, 1e-10 * p.k_in * delta);
  EXPECT_DOUBLE_EQ(elastic_energy(p.k_in, delta), 0.25 * p.k_in * delta * delta);
}

TEST(PaperContact, CohesionActsAtHminInsideContact) {
  ContactParams p = params();
  p.sliding = p.rolling = false;
  auto in = head_on(r0, 0.5 * r0, 1e-10, 2 * r0);
  const auto out = paper_contact(p, in);
  const double f_vdw = vdw::force(p.h_min, r0, 0.5 * r0, p.hamaker);
  EXPECT_NEAR(out.force_i.x, f_vdw - 0.5 * p.k_in * 1e-10, 1e-9 * f_vdw);
  EXPECT_EQ(out.force_i.y, 0.0);
}

// Sliding friction: magnitude mu_s F_el along the relative tangential velocity
// of j's contact point, each sphere with its own lever arm.
TEST(PaperContact, SlidingFrictionMagnitudeDirectionAndLeverArms) {
  ContactParams p = params();
  p.cohesion = false;
  p.rolling = false;
  const double ri = r0, rj = 0.5 * r0, delta = 1e-9;
  auto in = head_on(ri, rj, delta, 2 * r0);
  in.vj = {0.3, 2.0, 0.0};  // normal part 0.3 must be ignored
  const auto out = paper_contact(p, in);
  const double f_el = 0.5 * p.k_in * delta;
  EXPECT_NEAR(out.force_i.y, p.mu_s * f_el, 1e-10 * f_el);
  EXPECT_NEAR(out.force_i.x, -f_el, 1e-10 * f_el);
  // torque on i: r_ai x F_s, with r_ai = n d ri/(ri+rj); on j: r_aj x (-F_s), r_aj = -n d rj/(ri+rj)
  const double d = ri + rj - delta;
  EXPECT_NEAR(out.torque_i.z, d * ri / (ri + rj) * p.mu_s * f_el, 1e-12 * f_el * r0);
  EXPECT_NEAR(out.torque_j.z, d * rj / (ri + rj) * p.mu_s * f_el, 1e-12 * f_el * r0);
}

// A spinning sphere i drives j's contact point: v_t = -wi x r_ai.
TEST(PaperContact, SlidingFromSpinUsesContactPointVelocity) {
  ContactParams p = params();
  p.cohesion = false;
  p.rolling = false;
  const double ri = r0, rj = 2 * r0, delta = 1e-9;
  auto in = head_on(ri, rj, delta, 10 * r0);
  in.wi = {0, 0, 1e3};  // i's contact point moves along +y; j's relative to it along -y
  const auto out = paper_contact(p, in);
  EXPECT_LT(out.force_i.y, 0.0);
  EXPECT_NEAR(std::abs(out.force_i.y), p.mu_s * 0.5 * p.k_in * delta, 1e-10 * p.k_in * delta);
  // Spin of i about z is opposed: torque on i along -z.
  EXPECT_LT(out.torque_i.z, 0.0);
}

// Sliding friction conserves angular momentum about any point (equal and
// opposite forces at one contact point) -- exactly what the reference code's
// single lever arm broke for unequal radii.
TEST(PaperContact, SlidingFrictionConservesAngularMomentum) {
  ContactParams p = params();
  p.cohesion = false;
  p.rolling = false;
  ContactInput in = oblique(2e-9);
  const Vec3 xi = oblique_xi, nn = in.n;
  in.vi = {0.1, 0.4, -0.2};
  in.vj = {-1.0, 0.3, 0.5};
  in.wi = {1e4, -3e4, 2e4};
  in.wj = {-5e3, 1e3, 7e4};
  const Vec3 xj = xi + nn * in.d;
  const auto out = paper_contact(p, in);
  const Vec3 total = cross(xi, out.force_i) + cross(xj, -out.force_i) + out.torque_i + out.torque_j;
  const double scale = norm(out.force_i) * norm(xj);
  EXPECT_LT(norm(total), 1e-12 * scale);
}

// Rolling friction: torque of magnitude mu_r F_el |r_ai| on i opposing (wi - wj).
TEST(PaperContact, RollingFrictionMagnitudeAndDirection) {
  ContactParams p = params();
  p.cohesion = false;
  p.sliding = false;
  p.mu_r = 1e-2;
  const double ri = r0, rj = 0.5 * r0, delta = 1e-9;
  auto in = head_on(ri, rj, delta, 2 * r0);
  in.wi = {0, 0, 200.0};
  in.wj = {0, 0, -100.0};
  const auto out = paper_contact(p, in);
  const double f_el = 0.5 * p.k_in * delta;
  const double d = ri + rj - delta;
  EXPECT_NEAR(out.torque_i.z, -p.mu_r * f_el * d * ri / (ri + rj), 1e-12 * f_el * r0);
  EXPECT_NEAR(out.torque_j.z, +p.mu_r * f_el * d * rj / (ri + rj), 1e-12 * f_el * r0);
  EXPECT_EQ(out.torque_i.x, 0.0);
  EXPECT_EQ(out.torque_i.y, 0.0);
  // torque-only: no force
  EXPECT_NEAR(out.force_i.y, 0.0, 1e-30);
  EXPECT_NEAR(out.force_i.z, 0.0, 1e-30);
  // twisting (relative spin about n) is not resisted
  in.wi = {300.0, 0, 0};
  in.wj = {};
  const auto twist = paper_contact(p, in);
  EXPECT_EQ(norm(twist.torque_i), 0.0);
}

// Spring law (SlidingLaw::spring), closed forms. Contact along x, so the
// tangent plane is y-z.
namespace {
ContactParams spring_params() {
  ContactParams p = params();
  p.cohesion = false;
  p.rolling = false;
  p.sliding_law = SlidingLaw::spring;
  p.dt = 1e-11;
  return p;
}
constexpr double m0 = 9.42e-15;  // [g], ~ a 0.1 um sphere
}  // namespace

TEST(PaperContact, SpringHoldsASubCriticalStretchWithItsElasticForce) {
  const ContactParams p = spring_params();
  const double delta = 2e-9;
  ContactInput in = head_on(r0, r0, delta, 2 * r0);  // approaching: F_el = k_in delta / 2
  in.w = 2.0 / m0;
  const double f_el = 0.5 * p.k_in * delta;
  const double xi_c = p.mu_s * f_el / p.k_t();  // the stretch where it slides
  in.xi = {0.0, 0.3 * xi_c, -0.4 * xi_c};       // |xi| = 0.5 xi_c, at rest
  const auto out = paper_contact(p, in);
  EXPECT_DOUBLE_EQ(p.k_t(), p.k_out() / 7.0);
  EXPECT_NEAR(out.force_i.y, p.k_t() * in.xi.y, 1e-12 * p.mu_s * f_el);  // pulls i along j's displacement
  EXPECT_NEAR(out.force_i.z, p.k_t() * in.xi.z, 1e-12 * p.mu_s * f_el);
  EXPECT_NEAR(out.force_i.x, -f_el, 1e-9 * f_el);  // the normal force as before
  EXPECT_EQ(out.xi.y, in.xi.y);                   // at rest the stretch stays
  EXPECT_EQ(out.xi.z, in.xi.z);
}

TEST(PaperContact, SpringStretchGrowsBySlipTimesDtAndIsDampedByItsRestitution) {
  const ContactParams p = spring_params();
  ContactInput in = head_on(r0, 0.5 * r0, 2e-9, 2 * r0);
  const double mi = m0, mj = m0 / 8.0;
  in.w = 1.0 / mi + 1.0 / mj;
  in.vj = {0.0, 1e-3, 0.0};  // j's contact point moves along +y relative to i's [cm/s]
  const auto out = paper_contact(p, in);
  EXPECT_DOUBLE_EQ(out.xi.y, 1e-3 * p.dt);
  const double q = in.d / (in.ri + in.rj);
  const double mt = 1.0 / ((1.0 + 2.5 * q * q) * in.w);
  // damping ratio of an oscillator whose restitution is sqrt(k_out / k_in): exp(-zeta pi / sqrt(1 - zeta^2)) = eps
  const double zeta = p.tangential_damping_ratio();
  EXPECT_NEAR(std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta)), std::sqrt(p.k_out_over_k_in), 1e-12);
  const double eta = 2.0 * zeta * std::sqrt(p.k_t() * mt);
  EXPECT_NEAR(out.force_i.y, p.k_t() * out.xi.y + eta * 1e-3, 1e-12 * eta * 1e-3);
}

TEST(PaperContact, SpringSlidesWithTheKineticForceBeyondTheCoulombLimit) {
  const ContactParams p = spring_params();
  const double delta = 2e-9;
  ContactInput in = head_on(r0, r0, delta, 2 * r0);
  in.w = 2.0 / m0;
  const double f_el = 0.5 * p.k_in * delta, fmax = p.mu_s * f_el;
  in.xi = {0.0, 0.0, 3.0 * fmax / p.k_t()};  // stretched beyond what friction holds
  in.vj = {0.0, 0.0, 0.5};
  const auto out = paper_contact(p, in);
  EXPECT_NEAR(norm(Vec3{0.0, out.force_i.y, out.force_i.z}), fmax, 1e-12 * fmax);  // the paper's mu_s F_el
  EXPECT_GT(out.force_i.z, 0.0);
  EXPECT_NEAR(out.xi.z, out.force_i.z / p.k_t(), 1e-12 * std::abs(out.xi.z));  // the spring keeps what it carries
  // and the kinetic law at the same slip gives the same force
  ContactParams kin = p;
  kin.sliding_law = SlidingLaw::kinetic;
  EXPECT_NEAR(paper_contact(kin, in).force_i.z, out.force_i.z, 1e-12 * fmax);
}

TEST(PaperContact, SpringStretchIsTurnedIntoTheTangentPlaneWithItsLength) {
  const ContactParams p = spring_params();
  ContactInput in = head_on(r0, r0, 2e-9, 2 * r0);
  in.w = 2.0 / m0;
  const double xi_c = p.mu_s * 0.5 * p.k_in * 2e-9 / p.k_t();
  in.xi = Vec3{0.6, 0.0, 0.8} * (0.1 * xi_c);  // the contact turned: part of the old stretch is normal now
  const auto out = paper_contact(p, in);
  EXPECT_NEAR(out.xi.x, 0.0, 1e-15 * xi_c);
  EXPECT_NEAR(norm(out.xi), 0.1 * xi_c, 1e-12 * xi_c);
  EXPECT_GT(out.xi.z, 0.0);
  // with sliding switched off there is no tangential force and no stretch
  ContactParams off = p;
  off.sliding = false;
  const auto none = paper_contact(off, in);
  EXPECT_EQ(none.force_i.z, 0.0);
  EXPECT_EQ(norm2(none.xi), 0.0);
}

// Derivation as for the kinetic law above: the spring's force (elastic and
// damping parts, held or capped) acts at the one contact point, equal and
// opposite on i and j, so the contact's total angular momentum change is
// zero for unequal radii too. Both branches, in a general orientation.
TEST(PaperContact, SpringFrictionConservesAngularMomentum) {
  ContactParams p = spring_params();
  const double delta = 2e-9;
  ContactInput in = oblique(delta);  // receding: k_out
  const Vec3 xi_pos = oblique_xi, nn = in.n;
  in.w = 1.0 / m0 + 1.0 / (0.05 * m0);
  in.vi = {1e-4, 4e-4, -2e-4};
  in.vj = {-1e-3, 3e-4, 5e-4};
  in.wi = {10.0, -30.0, 20.0};
  in.wj = {-5.0, 1.0, 70.0};
  const Vec3 xj_pos = xi_pos + nn * in.d;
  const double fmax = p.mu_s * 0.5 * p.k_out() * delta;
  const Vec3 t1 = cross(nn, Vec3{1, 0, 0}) / norm(cross(nn, Vec3{1, 0, 0}));
  int held = 0, slid = 0;
  for (const double scale : {0.3, 5.0}) {  // a held stretch, then one beyond the Coulomb limit
    in.xi = t1 * (scale * fmax / p.k_t());
    const auto out = paper_contact(p, in);
    const Vec3 ft = out.force_i - nn * dot(out.force_i, nn);
    (norm(ft) < 0.999 * fmax ? held : slid) += 1;
    const Vec3 total = cross(xi_pos, out.force_i) + cross(xj_pos, -out.force_i) + out.torque_i + out.torque_j;
    EXPECT_GT(norm(out.torque_i), 0.0);
    EXPECT_LT(norm(total), 1e-12 * norm(out.force_i) * norm(xj_pos)) << "stretch " << scale << " x critical";
  }
  EXPECT_EQ(held, 1);
  EXPECT_EQ(slid, 1);
}

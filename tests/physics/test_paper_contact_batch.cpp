#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "physics/paper_contact.hpp"
#include "physics/paper_contact_batch.hpp"

using namespace dustagg;

namespace {

// Random overlapping pairs with unequal radii (0.5 ... 2 r0), overlaps up to
// 1e-2 (ri + rj), random velocities and spins; some pairs at rest or without
// spin, so that paper_contact()'s "negligible v_t" and "no spin" branches are
// taken too. Evaluated by the batch and one by one by paper_contact().
using namespace dustagg::contact_batch;

struct Case {
  std::vector<ContactInput> in;
  std::vector<double> batch;   // the chunks, the last one padded with copies of pair 0
  std::vector<double> spring;  // the spring law's chunks, the same way
  double get(std::size_t k, Field f) const { return batch[at(k, f)]; }
  double get(std::size_t k, SpringField f) const { return spring[at(k, f)]; }
};

Case make_case(std::size_t n, unsigned seed) {
  constexpr double r0 = 1e-5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.5 * r0, 2.0 * r0), ov(1e-6, 1e-2);
  Case c;
  const std::size_t chunks = (n + lanes - 1) / lanes;
  c.batch.assign(chunks * chunk_size, 0.0);
  c.spring.assign(chunks * spring_chunk_size, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    ContactInput in{};
    in.ri = r(rng);
    in.rj = r(rng);
    Vec3 dir{u(rng), u(rng), u(rng)};
    dir = dir * (1.0 / norm(dir));
    const double d = (in.ri + in.rj) * (1.0 - ov(rng));
    const Vec3 dx = dir * d;
    in.d2 = norm2(dx);
    in.d = std::sqrt(in.d2);
    in.n = dx * (1.0 / in.d);
    in.d2_prev = in.d2 * (1.0 + 1e-6 * u(rng));  // approaching or separating
    if (k % 7 != 3) {
      in.vi = {u(rng), u(rng), u(rng)};
      in.vj = {u(rng), u(rng), u(rng)};
    }
    if (k % 5 != 2) {
      in.wi = Vec3{u(rng), u(rng), u(rng)} * 1e4;
      in.wj = k % 3 == 0 ? in.wi : Vec3{u(rng), u(rng), u(rng)} * 1e4;
    }
    // spring law: stretches from none to ~1e-9 cm with a normal component,
    // so that both the held and the sliding branch are taken
    if (k % 4 != 1) in.xi = Vec3{u(rng), u(rng), u(rng)} * (k % 4 == 0 ? 1e-6 : k % 4 == 2 ? 1e-9 : 1e-12);
    in.w = 1.0 / (2.25 * in.ri * in.ri * in.ri * 4.18879) + 1.0 / (2.25 * in.rj * in.rj * in.rj * 4.18879);
    const Vec3 dv = in.vj - in.vi;
    const double vals[n_inputs] = {dx.x, dx.y, dx.z, in.d2_prev, in.ri, in.rj, dv.x, dv.y, dv.z,
                                   in.wi.x, in.wi.y, in.wi.z, in.wj.x, in.wj.y, in.wj.z};
    for (std::size_t q = 0; q < n_inputs; ++q) c.batch[at(k, Field(q))] = vals[q];
    const double svals[n_spring_inputs] = {in.xi.x, in.xi.y, in.xi.z, in.w};
    for (std::size_t q = 0; q < n_spring_inputs; ++q) c.spring[at(k, SpringField(q))] = svals[q];
    c.in.push_back(in);
  }
  for (std::size_t k = n; k < chunks * lanes; ++k) {
    for (std::size_t q = 0; q < n_inputs; ++q) c.batch[at(k, Field(q))] = c.batch[at(0, Field(q))];
    for (std::size_t q = 0; q < n_spring_inputs; ++q) c.spring[at(k, SpringField(q))] = c.spring[at(0, SpringField(q))];
  }
  return c;
}

void run_batch(const ContactParams& p, Case& c) {
  evaluate(p, c.batch.data(), c.batch.size() / chunk_size, c.spring.data());
}

// Every switch, with either sliding law.
std::vector<ContactParams> all_switches() {
  std::vector<ContactParams> ps;
  for (int m = 0; m < 16; ++m) {
    ContactParams p;
    p.k_in = 1.05e3;
    p.cohesion = m & 1;
    p.sliding = m & 2;
    p.rolling = m & 4;
    p.sliding_law = m & 8 ? SlidingLaw::spring : SlidingLaw::kinetic;
    p.dt = 1e-11;
    ps.push_back(p);
  }
  return ps;
}

double rel(double a, double b, double scale) { return std::abs(a - b) / scale; }

}  // namespace

TEST(PaperContactBatch, MatchesThePaperContactKernel) {
  // 61 pairs: 8 chunks, the last one padded
  Case c = make_case(61, 1234);
  for (const ContactParams& p : all_switches()) {
    run_batch(p, c);
    for (std::size_t k = 0; k < c.in.size(); ++k) {
      const ContactOutput ref = paper_contact(p, c.in[k]);
      const Vec3 got[3] = {{c.get(k, FX), c.get(k, FY), c.get(k, FZ)},
                           {c.get(k, TIX), c.get(k, TIY), c.get(k, TIZ)},
                           {c.get(k, TJX), c.get(k, TJY), c.get(k, TJZ)}};
      const Vec3 want[3] = {ref.force_i, ref.torque_i, ref.torque_j};
      for (int v = 0; v < 3; ++v) {
        const double scale = std::max(norm(want[v]), 1e-300);
        for (int q = 0; q < 3; ++q)
          EXPECT_LE(rel(got[v][q], want[v][q], scale), 1e-14)
              << "pair " << k << " output " << v << " component " << q << " cohesion " << p.cohesion
              << " sliding " << p.sliding << " rolling " << p.rolling << " spring "
              << (p.sliding_law == SlidingLaw::spring);
      }
    }
  }
}

// Stronger than needed by the physics, but what keeps the engine's results
// (and the golden hashes) unchanged: with -ffp-contract=off the batch does
// paper_contact()'s operations in its order, so it agrees bit for bit.
TEST(PaperContactBatch, AgreesBitForBitWithThePaperContactKernel) {
  Case c = make_case(37, 99);
  for (const ContactParams& p : all_switches()) {
    run_batch(p, c);
    std::size_t slid = 0, held = 0;  // spring law: both branches must be taken
    for (std::size_t k = 0; k < c.in.size(); ++k) {
      const ContactOutput ref = paper_contact(p, c.in[k]);
      if (p.sliding_law == SlidingLaw::spring && p.sliding)
        ++(norm2(ref.xi) < 0.99 * norm2(c.in[k].xi) ? slid : held);
      EXPECT_EQ(c.get(k, FX), ref.force_i.x);
      EXPECT_EQ(c.get(k, FY), ref.force_i.y);
      EXPECT_EQ(c.get(k, FZ), ref.force_i.z);
      EXPECT_EQ(c.get(k, TIX), ref.torque_i.x);
      EXPECT_EQ(c.get(k, TIY), ref.torque_i.y);
      EXPECT_EQ(c.get(k, TIZ), ref.torque_i.z);
      EXPECT_EQ(c.get(k, TJX), ref.torque_j.x);
      EXPECT_EQ(c.get(k, TJY), ref.torque_j.y);
      EXPECT_EQ(c.get(k, TJZ), ref.torque_j.z);
      if (p.sliding_law == SlidingLaw::spring) {
        EXPECT_EQ(c.get(k, XNX), ref.xi.x);
        EXPECT_EQ(c.get(k, XNY), ref.xi.y);
        EXPECT_EQ(c.get(k, XNZ), ref.xi.z);
      }
    }
    if (p.sliding_law == SlidingLaw::spring && p.sliding) {
      EXPECT_GE(slid, 5u);
      EXPECT_GE(held, 5u);
    }
  }
}

#include "physics/paper_contact_batch.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dustagg::contact_batch {

namespace {

// The spring law's constants (spring_friction() in paper_contact.hpp).
struct SpringConst {
  double dt, kt, inv_kt, two_zeta;
};

// One chunk; the lane loop has a fixed trip count and vectorises.
// Written out component by component in paper_contact()'s operation order.
template <bool Spring>
inline void chunk(double* __restrict q, double* __restrict g, double k_in, double k_out, double hamaker64,
                  double h_min, double mu_s, double vt2_min, double mu_r, double u2_min, SpringConst sp) {
  for (std::size_t c = 0; c < lanes; ++c) {
    const double dx = q[DX * lanes + c], dy = q[DY * lanes + c], dz = q[DZ * lanes + c];
    const double ri = q[RI * lanes + c], rj = q[RJ * lanes + c];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double d = std::sqrt(d2);
    const double inv = 1.0 / d;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;

    const double s = ri + rj;
    const double delta = s - d;
    const double k = d2 < q[D2P * lanes + c] ? k_in : k_out;
    const double f_el = 0.5 * k * delta;
    // vdw::force(h_min, ri, rj, A)
    const double d1 = h_min * (h_min + 2.0 * s);
    const double dd2 = d1 + 4.0 * ri * rj;
    const double rr = ri * rj;
    const double f_vdw = hamaker64 * rr * rr * rr * (h_min + s) / (d1 * d1 * dd2 * dd2);
    const double fn = f_vdw - f_el;
    double fx = nx * fn, fy = ny * fn, fz = nz * fn;

    const double qq = d / s;
    const double ai = qq * ri, aj = -qq * rj;
    const double raix = nx * ai, raiy = ny * ai, raiz = nz * ai;
    const double rajx = nx * aj, rajy = ny * aj, rajz = nz * aj;
    const double wix = q[WIX * lanes + c], wiy = q[WIY * lanes + c], wiz = q[WIZ * lanes + c];
    const double wjx = q[WJX * lanes + c], wjy = q[WJY * lanes + c], wjz = q[WJZ * lanes + c];

    // sliding: v_t = dv - (dv.n) n - wi x r_ai + wj x r_aj
    const double dvx = q[DVX * lanes + c], dvy = q[DVY * lanes + c], dvz = q[DVZ * lanes + c];
    const double dvn = dvx * nx + dvy * ny + dvz * nz;
    const double c1x = wiy * raiz - wiz * raiy, c1y = wiz * raix - wix * raiz, c1z = wix * raiy - wiy * raix;
    const double c2x = wjy * rajz - wjz * rajy, c2y = wjz * rajx - wjx * rajz, c2z = wjx * rajy - wjy * rajx;
    const double vtx = dvx - nx * dvn - c1x + c2x;
    const double vty = dvy - ny * dvn - c1y + c2y;
    const double vtz = dvz - nz * dvn - c1z + c2z;
    double fsx, fsy, fsz;
    if constexpr (Spring) {
      // spring_friction(): the stretch turned into the tangent plane, then grown by v_t dt
      const double xix = g[XIX * lanes + c], xiy = g[XIY * lanes + c], xiz = g[XIZ * lanes + c];
      const double xn = xix * nx + xiy * ny + xiz * nz;
      double x0 = xix - xn * nx, x1 = xiy - xn * ny, x2 = xiz - xn * nz;
      const double a2 = xix * xix + xiy * xiy + xiz * xiz, b2 = x0 * x0 + x1 * x1 + x2 * x2;
      const double keep = b2 > 0.0 ? std::sqrt(a2 / b2) : 1.0;
      x0 = x0 * keep;
      x1 = x1 * keep;
      x2 = x2 * keep;
      x0 = x0 + vtx * sp.dt;
      x1 = x1 + vty * sp.dt;
      x2 = x2 + vtz * sp.dt;
      const double mt = 1.0 / ((1.0 + 2.5 * qq * qq) * g[W * lanes + c]);
      const double eta = sp.two_zeta * std::sqrt(sp.kt * mt);
      double f0 = x0 * sp.kt + vtx * eta, f1 = x1 * sp.kt + vty * eta, f2c = x2 * sp.kt + vtz * eta;
      const double fmax = mu_s * f_el;
      const double f2 = f0 * f0 + f1 * f1 + f2c * f2c;
      const bool slip = f2 > fmax * fmax;
      const double scale = slip ? fmax / std::sqrt(f2) : 1.0;
      f0 = slip ? f0 * scale : f0;
      f1 = slip ? f1 * scale : f1;
      f2c = slip ? f2c * scale : f2c;
      x0 = slip ? f0 * sp.inv_kt : x0;
      x1 = slip ? f1 * sp.inv_kt : x1;
      x2 = slip ? f2c * sp.inv_kt : x2;
      const bool on = vt2_min == 0.0;  // sliding switched on
      fsx = on ? f0 : 0.0;
      fsy = on ? f1 : 0.0;
      fsz = on ? f2c : 0.0;
      g[XNX * lanes + c] = on ? x0 : 0.0;
      g[XNY * lanes + c] = on ? x1 : 0.0;
      g[XNZ * lanes + c] = on ? x2 : 0.0;
    } else {
      const double vt2 = vtx * vtx + vty * vty + vtz * vtz;
      const double ss = mu_s * f_el / std::sqrt(vt2);
      const bool slide = vt2 > vt2_min;
      fsx = slide ? vtx * ss : 0.0;
      fsy = slide ? vty * ss : 0.0;
      fsz = slide ? vtz * ss : 0.0;
    }

    // rolling: u = (wi - wj) x r_ai
    const double ewx = wix - wjx, ewy = wiy - wjy, ewz = wiz - wjz;
    const double ux = ewy * raiz - ewz * raiy, uy = ewz * raix - ewx * raiz, uz = ewx * raiy - ewy * raix;
    const double u2 = ux * ux + uy * uy + uz * uz;
    const double rs = -mu_r * f_el / std::sqrt(u2);
    const bool roll = u2 > u2_min;
    const double frx = roll ? ux * rs : 0.0, fry = roll ? uy * rs : 0.0, frz = roll ? uz * rs : 0.0;

    fx += fsx;
    fy += fsy;
    fz += fsz;
    q[FX * lanes + c] = fx;
    q[FY * lanes + c] = fy;
    q[FZ * lanes + c] = fz;
    // tau_i = r_ai x (F_s + F_r), tau_j = r_aj x (F_r - F_s)
    const double pX = fsx + frx, pY = fsy + fry, pZ = fsz + frz;
    const double mX = frx - fsx, mY = fry - fsy, mZ = frz - fsz;
    q[TIX * lanes + c] = raiy * pZ - raiz * pY;
    q[TIY * lanes + c] = raiz * pX - raix * pZ;
    q[TIZ * lanes + c] = raix * pY - raiy * pX;
    q[TJX * lanes + c] = rajy * mZ - rajz * mY;
    q[TJY * lanes + c] = rajz * mX - rajx * mZ;
    q[TJZ * lanes + c] = rajx * mY - rajy * mX;
  }
}

}  // namespace

// Switched-off terms become thresholds nothing exceeds (a zero Hamaker
// constant gives f_vdw = +0 exactly, as paper_contact()'s 0.0 does), since
// selects on a loop-invariant flag do not vectorise.
void evaluate(const ContactParams& p, double* batch, std::size_t n_chunks, double* spring) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double k_in = p.k_in, k_out = p.k_out(), a64 = p.cohesion ? p.hamaker * (64.0 / 6.0) : 0.0;
  const double vt2_min = p.sliding && p.mu_s > 0.0 ? 1e-30 : inf, u2_min = p.rolling && p.mu_r > 0.0 ? 1e-300 : inf;
  if (p.sliding_law == SlidingLaw::spring) {
    if (!spring) throw std::invalid_argument("contact_batch::evaluate: the spring law needs its state array");
    const double kt = p.k_t();
    const SpringConst sp{p.dt, kt, 1.0 / kt, 2.0 * p.tangential_damping_ratio()};
    const double on = p.sliding && p.mu_s > 0.0 ? 0.0 : inf;  // the spring law has no v_t threshold
    for (std::size_t ch = 0; ch < n_chunks; ++ch)
      chunk<true>(batch + ch * chunk_size, spring + ch * spring_chunk_size, k_in, k_out, a64, p.h_min, p.mu_s, on, p.mu_r, u2_min, sp);
  } else {
    for (std::size_t ch = 0; ch < n_chunks; ++ch)
      chunk<false>(batch + ch * chunk_size, nullptr, k_in, k_out, a64, p.h_min, p.mu_s, vt2_min, p.mu_r, u2_min, {});
  }
}

}  // namespace dustagg::contact_batch

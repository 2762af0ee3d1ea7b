#include "physics/paper_contact_batch.hpp"

#include <cmath>
#include <limits>

namespace dustagg {

namespace {

// The loop itself, with restrict-qualified arrays so that it vectorises.
// Written out component by component in paper_contact()'s operation order.
void batch_loop(std::size_t n, const double* __restrict dx_, const double* __restrict dy_,
                const double* __restrict dz_, const double* __restrict d2p_, const double* __restrict ri_,
                const double* __restrict rj_, const double* __restrict dvx_, const double* __restrict dvy_,
                const double* __restrict dvz_, const double* __restrict wix_, const double* __restrict wiy_,
                const double* __restrict wiz_, const double* __restrict wjx_, const double* __restrict wjy_,
                const double* __restrict wjz_, double* __restrict fx_, double* __restrict fy_,
                double* __restrict fz_, double* __restrict tix_, double* __restrict tiy_, double* __restrict tiz_,
                double* __restrict tjx_, double* __restrict tjy_, double* __restrict tjz_, double k_in,
                double k_out, double hamaker64, double h_min, double mu_s, double vt2_min, double mu_r,
                double u2_min) {
  for (std::size_t c = 0; c < n; ++c) {
    const double dx = dx_[c], dy = dy_[c], dz = dz_[c];
    const double ri = ri_[c], rj = rj_[c];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double d = std::sqrt(d2);
    const double inv = 1.0 / d;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;

    const double s = ri + rj;
    const double delta = s - d;
    const double k = d2 < d2p_[c] ? k_in : k_out;
    const double f_el = 0.5 * k * delta;
    // vdw::force(h_min, ri, rj, A)
    const double d1 = h_min * (h_min + 2.0 * s);
    const double dd2 = d1 + 4.0 * ri * rj;
    const double rr = ri * rj;
    const double f_vdw = hamaker64 * rr * rr * rr * (h_min + s) / (d1 * d1 * dd2 * dd2);
    const double fn = f_vdw - f_el;
    double fx = nx * fn, fy = ny * fn, fz = nz * fn;

    const double q = d / s;
    const double ai = q * ri, aj = -q * rj;
    const double raix = nx * ai, raiy = ny * ai, raiz = nz * ai;
    const double rajx = nx * aj, rajy = ny * aj, rajz = nz * aj;
    const double wix = wix_[c], wiy = wiy_[c], wiz = wiz_[c];
    const double wjx = wjx_[c], wjy = wjy_[c], wjz = wjz_[c];

    // sliding: v_t = dv - (dv.n) n - wi x r_ai + wj x r_aj
    const double dvx = dvx_[c], dvy = dvy_[c], dvz = dvz_[c];
    const double dvn = dvx * nx + dvy * ny + dvz * nz;
    const double c1x = wiy * raiz - wiz * raiy, c1y = wiz * raix - wix * raiz, c1z = wix * raiy - wiy * raix;
    const double c2x = wjy * rajz - wjz * rajy, c2y = wjz * rajx - wjx * rajz, c2z = wjx * rajy - wjy * rajx;
    const double vtx = dvx - nx * dvn - c1x + c2x;
    const double vty = dvy - ny * dvn - c1y + c2y;
    const double vtz = dvz - nz * dvn - c1z + c2z;
    const double vt2 = vtx * vtx + vty * vty + vtz * vtz;
    const double ss = mu_s * f_el / std::sqrt(vt2);
    const bool slide = vt2 > vt2_min;
    const double fsx = slide ? vtx * ss : 0.0, fsy = slide ? vty * ss : 0.0, fsz = slide ? vtz * ss : 0.0;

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
    fx_[c] = fx;
    fy_[c] = fy;
    fz_[c] = fz;
    // tau_i = r_ai x (F_s + F_r), tau_j = r_aj x (F_r - F_s)
    const double pX = fsx + frx, pY = fsy + fry, pZ = fsz + frz;
    const double mX = frx - fsx, mY = fry - fsy, mZ = frz - fsz;
    tix_[c] = raiy * pZ - raiz * pY;
    tiy_[c] = raiz * pX - raix * pZ;
    tiz_[c] = raix * pY - raiy * pX;
    tjx_[c] = rajy * mZ - rajz * mY;
    tjy_[c] = rajz * mX - rajx * mZ;
    tjz_[c] = rajx * mY - rajy * mX;
  }
}

}  // namespace

// Switched-off terms become thresholds nothing exceeds (a zero Hamaker
// constant gives f_vdw = +0 exactly, as paper_contact()'s 0.0 does), since
// selects on a loop-invariant flag do not vectorise.
void paper_contact_batch(const ContactParams& p, const ContactBatch& b, std::size_t n) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  batch_loop(n, b.dx, b.dy, b.dz, b.d2_prev, b.ri, b.rj, b.dvx, b.dvy, b.dvz, b.wix, b.wiy, b.wiz, b.wjx, b.wjy,
             b.wjz, b.fx, b.fy, b.fz, b.tix, b.tiy, b.tiz, b.tjx, b.tjy, b.tjz, p.k_in, p.k_out(),
             p.cohesion ? p.hamaker * (64.0 / 6.0) : 0.0, p.h_min, p.mu_s, p.sliding && p.mu_s > 0.0 ? 1e-30 : inf,
             p.mu_r, p.rolling && p.mu_r > 0.0 ? 1e-300 : inf);
}

}  // namespace dustagg

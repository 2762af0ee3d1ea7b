#pragma once
// Parameters of the paper contact model (SPEC section 2). cgs units.
// Validation of user values happens where they are read (io/), and once more
// in validate(), which every entry point calls before a run.

namespace dustagg {

// What the sliding friction is (physics/paper_contact.hpp).
//   kinetic  the paper's law: mu_s F_el against the slip velocity, always. In
//            discrete time it holds no tangential load below mu_s F_el (the
//            force flips sign each step), so a calm aggregate creeps at a
//            rate ~ dt (results/validation/README.md, study d).
//   spring   a tangential spring stretched by the slip, with a little damping,
//            capped at mu_s F_el (Cundall and Strack 1979): it holds a
//            sub-critical load still, and slides with the paper's mu_s F_el
//            above it. Not the paper's model; experimental.
enum class SlidingLaw { kinetic, spring };

struct ContactParams {
  double hamaker = 4.7e-12;      // A_H [erg]
  double h_min = 5e-6;           // smallest surface gap in the vdW law [cm] (0.5 r0)
  double k_in = 1.05e3;          // loading spring constant [g/s^2]; set per collision by the stiffness rule
  double k_out_over_k_in = 0.4;  // unloading / loading stiffness; restitution eps = sqrt(ratio)
  double mu_s = 0.1;             // kinetic sliding friction coefficient [-]
  double mu_r = 1e-5;            // rolling friction coefficient [-]
  bool cohesion = true;          // van der Waals attraction on/off
  bool sliding = true;           // sliding friction on/off
  bool rolling = true;           // rolling friction on/off
  SlidingLaw sliding_law = SlidingLaw::kinetic;
  double dt = 0.0;               // [s] time step over which the spring law integrates the slip (set by the engine)

  double k_out() const { return k_out_over_k_in * k_in; }
  // Spring law: tangential stiffness [g/s^2], k_out / 7, so that a contact of
  // two solid spheres oscillates tangentially at the frequency of its normal
  // unloading spring (F_el = k delta / 2, and the tangential mass of the
  // contact point is 2/7 of the reduced mass): the time step resolves both.
  double k_t() const { return k_out() / 7.0; }
  // Spring law: damping ratio of the tangential spring, that of a damped
  // oscillator whose restitution is the normal one, sqrt(k_out / k_in).
  double tangential_damping_ratio() const;
};

// Throws ConfigError naming the offending key (prefix "contact.") if a value is
// outside its physical range or not finite.
void validate(const ContactParams& p);

}  // namespace dustagg

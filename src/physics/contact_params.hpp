#pragma once
// Parameters of the paper contact model (SPEC section 2). cgs units.
// Validation of user values happens where they are read (io/), and once more
// in validate(), which every entry point calls before a run.

namespace dustagg {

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

  double k_out() const { return k_out_over_k_in * k_in; }
};

// Throws ConfigError naming the offending key (prefix "contact.") if a value is
// outside its physical range or not finite.
void validate(const ContactParams& p);

}  // namespace dustagg

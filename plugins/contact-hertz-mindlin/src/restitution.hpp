#pragma once

namespace quicksand::contact {

/// How the Hertz dashpot coefficient alpha (F_d = alpha sqrt(m* k) delta^(1/4) v_n) follows from
/// the restitution e. physics.md section 2.4 gives the rebound each form really produces.
enum class DampingForm {
  restitution,  ///< alpha chosen so that an isolated collision rebounds with e (force clipped)
  tsuji,        ///< alpha = sqrt(5) |ln e| / sqrt(pi^2 + ln^2 e) (Tsuji et al. 1992; LIGGGHTS)
  mfix,         ///< alpha = 2 |ln e| / sqrt(pi^2 + ln^2 e) (MFIX-DEM's linear formula)
};

/// Rebound ratio of an isolated Hertz collision with dashpot coefficient alpha and the total
/// normal force clipped at zero, from the dimensionless impact equation (velocity independent).
double hertz_rebound(double alpha);

/// The dashpot coefficient alpha for restitution `e` in (0, 1] under `form`.
double hertz_damping(double e, DampingForm form);

}  // namespace quicksand::contact

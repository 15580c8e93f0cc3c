#pragma once

namespace quicksand::contact {

/// How the Hertz dashpot coefficient alpha (F_d = alpha sqrt(m* k) delta^(1/4) v_n) follows from
/// the restitution e. docs/theory.md §2.4 gives the rebound each form really produces.
enum class DampingForm {
  restitution,  ///< alpha chosen so that an isolated collision rebounds with e (force clipped)
  tsuji,        ///< alpha = sqrt(5) |ln e| / sqrt(pi^2 + ln^2 e) (Tsuji et al. 1992; LIGGGHTS)
  mfix,         ///< alpha = 2 |ln e| / sqrt(pi^2 + ln^2 e) (MFIX-DEM's linear formula)
};

/// Rebound ratio of an isolated Hertz collision with dashpot coefficient alpha and the total
/// normal force clipped at zero, from the dimensionless impact equation (velocity independent).
double hertz_rebound(double alpha);

/// The lowest restitution the `restitution` form accepts: alpha grows like e^(-1/2) as e falls
/// (alpha = 35 at 0.001), and an explicit step is stable only for alpha w dt < 2.
inline constexpr double min_true_restitution = 0.01;

/// The dashpot coefficient alpha for restitution `e` under `form`: e in [0, 1] for tsuji and mfix
/// (their |ln e| / sqrt(pi^2 + ln^2 e) tends to 1 at e = 0), [min_true_restitution, 1] for
/// restitution.
double hertz_damping(double e, DampingForm form);

/// |ln e| / sqrt(pi^2 + ln^2 e), the damping ratio of a linear oscillator that rebounds with e
/// (1, critical damping, at e = 0).
double damping_ratio(double e);

}  // namespace quicksand::contact

#pragma once
#include "contact_loop.hpp"
#include "quicksand/parallel/threads.hpp"
#include "threaded_contact_loop.hpp"

namespace quicksand::contact {

/// Runs `kernel(input, coefficients, history) -> ContactOutput` over every touching pair and
/// particle-wall contact of `view`, applying forces and torques (tangential and rolling).
/// History of pairs that do not touch is reset to zero. `C` must have a `rolling_friction` member.
/// `scratch` is kept by the caller between calls. The pairs are screened first (a branch-free
/// pass) so that the force pass has no unpredictable branch on contact. With AVX2 the force pass
/// runs in blocks (gather, a vectorised evaluation, scatter); without, one pair at a time through
/// lane 0 (no round trip through memory). Both paths do the same arithmetic. With more than one
/// thread each thread takes the pairs of its own particles (add_pair_forces_threaded()), with
/// the same bits as one thread. The kernel must store 3 doubles of history.
template <class C, class Kernel>
void add_contact_forces(ContactView& view, const PairTable<C>& table, Rolling rolling, ContactScratch<C>& scratch,
                        Kernel&& kernel) {
  const bool threaded = parallel::threads_in_use() > 1 && view.pairs.size() >= parallel::threshold();
  if (threaded)
    add_pair_forces_threaded(view, table, rolling, scratch, kernel);
  else
    add_pair_forces_serial(view, table, rolling, scratch, kernel);
  add_wall_forces(view, table, rolling, threaded, kernel);
}

}  // namespace quicksand::contact

#pragma once
// core/collision: the order in which a motion check visits the interior
// states of a densely interpolated straight motion when only its validity is
// wanted (not where it first fails): midpoints first, then the midpoints of
// the halves, and so on (van der Corput-like bisection). A motion through an
// obstacle then fails after a few checks instead of after the sweep up to
// the obstacle; a valid motion costs the same, since the set of states is
// unchanged (so is the answer: each state is checked once, in another order).

#include <cstddef>
#include <vector>

namespace tasp::collision {

// States 1..steps-1 (state i at fraction i/steps; the ends 0 and steps are
// not included), each exactly once, in bisection order.
std::vector<std::size_t> bisectionOrder(std::size_t steps);

}  // namespace tasp::collision

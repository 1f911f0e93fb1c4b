// Whether a closed liner outline crosses itself.
#pragma once

#include <millsim/plugin_api.h>

#include <optional>
#include <utility>
#include <vector>

namespace millsim {

// The first pair of primitives (by index, first < second) that cross, touch or overlap
// anywhere but at the vertex two neighbours share; none for a simple closed outline.
// `tolerance` [m] is how close to a shared vertex a meeting point may be and still count as
// that vertex. A primitive with a non-finite number counts as crossing its neighbour.
// O(n log n) for an outline round an axis (a sweep along x): meant for set-up.
std::optional<std::pair<int, int>> first_crossing(const std::vector<millsim_primitive>& outline,
                                                  double tolerance);

} // namespace millsim

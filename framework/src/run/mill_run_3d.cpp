#include "run/mill_run.hpp"

#include "core3d/energy_watch_3d.hpp"
#include "run/mill_run_loop.hpp"

namespace millsim {

template RunOutcome run_mill<Engine3d>(Engine3d&, const RunSchedule&, RunState&,
                                       const RunControlOf<Engine3d>&);

} // namespace millsim

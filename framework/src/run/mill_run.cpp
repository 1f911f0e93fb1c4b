#include "run/mill_run.hpp"

#include "run/mill_run_loop.hpp"

namespace millsim {

template RunOutcome run_mill<Engine>(Engine&, const RunSchedule&, RunState&,
                                     const RunControlOf<Engine>&);

} // namespace millsim

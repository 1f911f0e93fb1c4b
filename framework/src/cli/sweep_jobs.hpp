// How many threads a sweep (or a prediction) uses on this process by default.
#pragma once

namespace millsim::cli {

// All cores, shared between the MPI ranks that mpirun put on this node.
int default_sweep_jobs();

} // namespace millsim::cli

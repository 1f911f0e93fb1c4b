#include "cli/sweep_jobs.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace millsim::cli {

int default_sweep_jobs() {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int ranks_here = local ? std::max(1, std::atoi(local)) : 1;
  return std::max(1, cores / ranks_here);
}

} // namespace millsim::cli

// Built instead of mpi_transport.cpp when MPI is not found or MILLSIM_WITH_MPI is off.
#include "study/transport.hpp"

#include <stdexcept>

namespace millsim {

std::unique_ptr<Transport> make_mpi_transport() {
  throw std::runtime_error("this millsim was built without MPI (MILLSIM_WITH_MPI=OFF or OpenMPI "
                           "not found); install libopenmpi-dev and rebuild, or run without mpirun");
}

} // namespace millsim

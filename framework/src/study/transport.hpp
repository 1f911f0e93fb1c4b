// How the cases of a sweep are spread over processes: one process (LocalTransport), or the
// ranks of an MPI job (make_mpi_transport, when built with MPI). Rank 0 writes every file;
// the other ranks send it their outcomes as text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

class Transport {
public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Rank 0's list of the cases still to run, handed to every rank.
  virtual void broadcast(std::vector<int>& pending) = 0;
  // From a rank other than 0.
  virtual void send_to_root(const std::string& message) = 0;
  // On rank 0: a message from another rank; waits for one when `wait`, else null if none.
  virtual std::optional<std::string> receive(bool wait) = 0;
};

class LocalTransport final : public Transport {
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void broadcast(std::vector<int>&) override {}
  void send_to_root(const std::string&) override {}
  std::optional<std::string> receive(bool) override { return std::nullopt; }
};

// True when this process was started by mpirun (OpenMPI or a PMIx launcher).
bool launched_by_mpirun();

// Initialises MPI (thread support: funneled; only the calling thread uses MPI) and
// finalises it when destroyed. Throws std::runtime_error when millsim was built without MPI.
std::unique_ptr<Transport> make_mpi_transport();

} // namespace millsim

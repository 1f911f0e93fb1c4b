// The MPI transport: rank 0 broadcasts the pending cases; the other ranks send each
// outcome to rank 0 as one message of chars, tag outcome_tag.
#include "study/transport.hpp"

#include <mpi.h>

#include <exception>
#include <stdexcept>

namespace millsim {

namespace {

constexpr int outcome_tag = 1;

class MpiTransport final : public Transport {
public:
  MpiTransport() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiTransport() override {
    // Failing on one rank: the others would wait for it forever, so end the whole job.
    if (std::uncaught_exceptions() > 0) MPI_Abort(MPI_COMM_WORLD, 1);
    MPI_Barrier(MPI_COMM_WORLD); // no rank leaves while rank 0 may still be receiving
    MPI_Finalize();
  }
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void broadcast(std::vector<int>& pending) override {
    int n = static_cast<int>(pending.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    pending.resize(static_cast<size_t>(n));
    MPI_Bcast(pending.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
  }

  void send_to_root(const std::string& message) override {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, outcome_tag,
             MPI_COMM_WORLD);
  }

  std::optional<std::string> receive(bool wait) override {
    MPI_Status status;
    if (wait) {
      MPI_Probe(MPI_ANY_SOURCE, outcome_tag, MPI_COMM_WORLD, &status);
    } else {
      int flag = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, outcome_tag, MPI_COMM_WORLD, &flag, &status);
      if (!flag) return std::nullopt;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string message(static_cast<size_t>(count), '\0');
    MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, outcome_tag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return message;
  }

private:
  int rank_ = 0;
  int size_ = 1;
};

} // namespace

std::unique_ptr<Transport> make_mpi_transport() {
  return std::make_unique<MpiTransport>();
}

} // namespace millsim

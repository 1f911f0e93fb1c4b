// Runs work items on a pool of threads and hands each result back on the calling thread,
// so that all output happens on one thread (the one that may also use MPI).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <queue>
#include <thread>
#include <vector>

namespace millsim {

template <class Result> class CasePool {
public:
  using Work = std::function<Result(size_t)>;
  using Done = std::function<void(size_t, Result&&)>;

  // Runs work(0 .. count - 1) on `jobs` threads, calling done(k, result) on this thread as
  // results come in and idle() about every `poll_ms` while waiting. An exception thrown by
  // work(k) never leaves its thread: the other items still run and are handed back, and the
  // first such exception is rethrown here once all have finished.
  static void run(int jobs, size_t count, const Work& work, const Done& done,
                  const std::function<void()>& idle, int poll_ms = 100) {
    std::mutex mutex;
    std::condition_variable ready;
    std::queue<std::pair<size_t, std::optional<Result>>> finished;
    std::exception_ptr first_error;
    size_t next = 0;
    std::vector<std::jthread> threads;
    for (int t = 0; t < jobs && static_cast<size_t>(t) < count; ++t)
      threads.emplace_back([&] {
        for (;;) {
          size_t k = 0;
          {
            std::lock_guard lock(mutex);
            if (next == count) return;
            k = next++;
          }
          std::optional<Result> r;
          std::exception_ptr error;
          try {
            r.emplace(work(k));
          } catch (...) {
            error = std::current_exception();
          }
          std::lock_guard lock(mutex);
          if (error && !first_error) first_error = error;
          finished.emplace(k, std::move(r));
          ready.notify_one();
        }
      });
    for (size_t handled = 0; handled < count;) {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, std::chrono::milliseconds(poll_ms), [&] { return !finished.empty(); });
      while (!finished.empty()) {
        auto [k, r] = std::move(finished.front());
        finished.pop();
        lock.unlock();
        if (r) done(k, std::move(*r));
        ++handled;
        lock.lock();
      }
      lock.unlock();
      if (idle) idle();
    }
    for (auto& t : threads)
      t.join();
    if (first_error) std::rethrow_exception(first_error);
  }
};

} // namespace millsim

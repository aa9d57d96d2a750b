// A fixed set of threads that run one job at a time, each on its own part: a run places (and a
// sink formats) a chunk of samples per job, so the threads are started once per run rather than
// once per chunk. Between jobs the threads spin briefly before they sleep: waking a sleeping
// thread costs tens of microseconds on a virtual machine, a few per cent of a chunk's work.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace splinepace::job {

class WorkerPool {
 public:
  /// `workers` parts per job (at least 1): the caller runs part 0, workers - 1 threads the rest
  /// (fewer where the system starts no more threads; size() tells).
  explicit WorkerPool(unsigned workers);
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

  unsigned size() const { return workers_; }
  /// Runs job(part) for every part in [0, size()) and returns when all have finished;
  /// rethrows the exception of the lowest part that threw, if any.
  void run(const std::function<void(unsigned)>& job);

 private:
  void serve(unsigned part);

  unsigned workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::atomic<std::size_t> generation_{0};  // jobs started (changed under mutex_, read by spinners)
  std::atomic<unsigned> running_{0};        // threads still on the current job
  bool stopping_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace splinepace::job

#include "worker_pool.hpp"

#include <algorithm>
#include <system_error>

namespace splinepace::job {
namespace {

/// Spins while `busy()` for up to about 50 microseconds; returns whether it stopped being busy.
template <class Busy>
bool spin(Busy busy) {
  for (int i = 0; i < 20000; ++i) {
    if (!busy()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  return !busy();
}

}  // namespace

WorkerPool::WorkerPool(unsigned workers) : workers_(std::max(1u, workers)), errors_(workers_) {
  for (unsigned part = 1; part < workers_; ++part) {
    try {
      threads_.emplace_back([this, part] { serve(part); });
    } catch (const std::system_error&) {  // no more threads (or none, as in a browser): fewer parts
      workers_ = part;
      break;
    }
  }
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    generation_.fetch_add(1);
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::serve(unsigned part) {
  std::size_t seen = 0;
  for (;;) {
    if (!spin([&] { return generation_.load(std::memory_order_acquire) == seen; })) {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return generation_.load(std::memory_order_relaxed) != seen; });
    }
    const std::function<void(unsigned)>* job;
    {
      const std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = generation_.load(std::memory_order_relaxed);
      job = job_;
    }
    std::exception_ptr error;
    try {
      (*job)(part);
    } catch (...) {
      error = std::current_exception();
    }
    errors_[part] = error;
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      const std::lock_guard lock(mutex_);  // the waiter checks under the lock: no lost wake-up
      done_.notify_one();
    }
  }
}

void WorkerPool::run(const std::function<void(unsigned)>& job) {
  {
    const std::lock_guard lock(mutex_);
    job_ = &job;
    running_.store(workers_ - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  if (workers_ > 1) start_.notify_all();
  try {
    job(0);
    errors_[0] = nullptr;
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  if (!spin([&] { return running_.load(std::memory_order_acquire) != 0; })) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return running_.load(std::memory_order_acquire) == 0; });
  }
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace splinepace::job

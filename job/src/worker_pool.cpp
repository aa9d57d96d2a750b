#include "worker_pool.hpp"

#include <algorithm>
#include <system_error>

namespace splinepace::job {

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
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::serve(unsigned part) {
  std::size_t seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* job;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
    }
    std::exception_ptr error;
    try {
      (*job)(part);
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex_);
    errors_[part] = error;
    if (--running_ == 0) done_.notify_one();
  }
}

void WorkerPool::run(const std::function<void(unsigned)>& job) {
  {
    const std::lock_guard lock(mutex_);
    job_ = &job;
    running_ = workers_ - 1;
    ++generation_;
  }
  start_.notify_all();
  try {
    job(0);
    errors_[0] = nullptr;
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return running_ == 0; });
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace splinepace::job

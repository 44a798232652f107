#include "sim/task_pool.h"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace opensim::sim {
namespace {

thread_local bool insideTask = false;
std::mutex poolMutex;  // guards `pool`, the shared pool
std::unique_ptr<TaskPool> pool;

void runSerially(int count, const std::function<void(int)>& task) {
  for (int k = 0; k < count; ++k) task(k);
}

}  // namespace

int defaultThreadCount() {
  const char* text = std::getenv("OPENSIM_THREADS");
  if (text == nullptr || *text == '\0') {
    const unsigned hardware = std::thread::hardware_concurrency();
    return hardware == 0 ? 1 : int(hardware);
  }
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  if (*end != '\0' || n < 1 || n > 1024)
    throw std::invalid_argument("OPENSIM_THREADS: expected an integer from 1 to 1024, got '" +
                                std::string(text) + "'");
  return int(n);
}

TaskPool::TaskPool(int threads) {
  if (threads < 1)
    throw std::invalid_argument("TaskPool: threads must be >= 1, got " + std::to_string(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void TaskPool::run(int count, const std::function<void(int)>& task) {
  if (count <= 0) return;
  std::unique_lock busy(busy_, std::try_to_lock);
  if (workers_.empty() || count == 1 || insideTask || !busy.owns_lock()) {
    runSerially(count, task);
    return;
  }
  std::uint64_t batch;
  {
    std::lock_guard lock(m_);
    task_ = &task;
    count_ = count;
    next_ = finished_ = 0;
    failedAt_ = -1;
    failure_ = nullptr;
    batch = ++batch_;
  }
  wake_.notify_all();
  drain(batch);
  std::unique_lock lock(m_);
  done_.wait(lock, [&] { return finished_ == count_; });
  task_ = nullptr;
  if (failure_) std::rethrow_exception(failure_);
}

void TaskPool::drain(std::uint64_t batch) {
  std::unique_lock lock(m_);
  while (batch_ == batch && next_ < count_) {
    const int k = next_++;
    lock.unlock();
    std::exception_ptr error;
    insideTask = true;
    try {
      (*task_)(k);
    } catch (...) {
      error = std::current_exception();
    }
    insideTask = false;
    lock.lock();
    if (error && (failedAt_ < 0 || k < failedAt_)) {
      failedAt_ = k;
      failure_ = error;
    }
    if (++finished_ == count_) done_.notify_all();
  }
}

void TaskPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(m_);
      wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
      if (stop_) return;
      seen = batch_;
    }
    drain(seen);
  }
}

TaskPool& taskPool() {
  std::lock_guard lock(poolMutex);
  if (!pool) pool = std::make_unique<TaskPool>(defaultThreadCount());
  return *pool;
}

void setThreadCount(int threads) {
  auto replacement = std::make_unique<TaskPool>(threads);
  std::lock_guard lock(poolMutex);
  pool = std::move(replacement);
}

int threadCount() {
  return taskPool().threads();
}

}  // namespace opensim::sim

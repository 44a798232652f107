// A small pool of threads for the simulation's loops over particles. The caller splits its
// work into tasks chosen from the problem alone (never from the thread count or from timing)
// and each task writes only its own outputs, so a result is bit-identical for any number of
// threads: which thread runs a task changes nothing but the time.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace opensim::sim {

class TaskPool {
 public:
  explicit TaskPool(int threads);  // >= 1: the calling thread plus threads - 1 workers
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  int threads() const { return int(workers_.size()) + 1; }

  // Runs task(k) for every k in [0, count) and returns when all have run; the caller works
  // too. A task that throws: the exception of the lowest such k is rethrown here. Called from
  // inside a task, or while another thread's run is in progress, the tasks run one after
  // another on the calling thread (same results, no deadlock).
  void run(int count, const std::function<void(int)>& task);

 private:
  void work();                      // a worker's loop
  void drain(std::uint64_t batch);  // takes tasks of `batch` until none are left

  std::vector<std::thread> workers_;
  std::mutex busy_;  // held by the thread whose run() is using the workers
  std::mutex m_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0, next_ = 0, finished_ = 0;
  std::uint64_t batch_ = 0;  // bumped by each run(); workers wait for a new value
  bool stop_ = false;
  int failedAt_ = -1;
  std::exception_ptr failure_;
};

// OPENSIM_THREADS when set (an integer from 1 to 1024; anything else is an error naming the
// variable), otherwise the machine's hardware threads.
int defaultThreadCount();
// The pool the forces use, of defaultThreadCount() threads unless setThreadCount was called.
TaskPool& taskPool();
// Replaces the shared pool with one of `threads` threads (>= 1); not while it is running.
void setThreadCount(int threads);
int threadCount();

}  // namespace opensim::sim

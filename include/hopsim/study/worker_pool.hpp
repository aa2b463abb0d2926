// Numbered tasks run in forked worker processes, each fed one task at a
// time, so a slow task never holds the others up. Processes, not threads:
// what a task runs need not be thread-safe (ODE here has no multi-threaded
// collision support). The pool knows nothing of what a task is: a task
// number goes down a pipe, the text the task returns comes back up another.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hopsim {

struct TaskResult {
  size_t worker = 0;       // the worker that ran it, idle again
  std::uint32_t task = 0;  // the number it was sent
  bool failed = false;     // the task threw: text is the exception's message
  std::string text;        // what the task returned
};

class WorkerPool {
 public:
  // Runs in a worker for each task number it is sent.
  using Task = std::function<std::string(std::uint32_t task)>;

  // Forks worker_count workers. They ignore SIGINT (the parent decides what
  // an interrupt means) and die with the parent. Throws EnvironmentError
  // when a pipe or a process cannot be made.
  WorkerPool(int worker_count, const Task& task);
  ~WorkerPool();  // kills and reaps the workers still there
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  size_t size() const { return workers_.size(); }
  bool busy(size_t worker) const { return workers_[worker].task >= 0; }

  // Gives an idle worker a task; throws EnvironmentError when the worker is gone.
  void send(size_t worker, std::uint32_t task);

  // Waits up to timeout_ms for busy workers (less when a signal arrives) and
  // calls on_result for each task that finished, in the order they finished.
  // Throws EnvironmentError naming the task when a busy worker ended
  // without a result (killed, or crashed).
  void poll_results(int timeout_ms, const std::function<void(const TaskResult&)>& on_result);

  // kill_signal 0: closes the request pipes, so workers exit once their task
  // is done; otherwise sends them kill_signal. Waits for every worker.
  void stop(int kill_signal = 0);

 private:
  struct Worker {
    pid_t pid = -1;
    int requests = -1;     // the parent writes task numbers here
    int results = -1;      // and reads results here
    long task = -1;        // in progress, -1 when idle
    std::string received;  // result bytes read so far
  };
  void start_worker(const Task& task);
  std::vector<Worker> workers_;
};

}  // namespace hopsim

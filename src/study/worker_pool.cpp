#include "hopsim/study/worker_pool.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

std::string errno_text() { return std::strerror(errno); }

bool write_all(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool read_all(int fd, char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::read(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Messages on the pipes: parent -> worker a 4-byte task number; worker ->
// parent the task number, a 4-byte status (0 done, 1 failed), a 4-byte
// length and the text.
constexpr size_t kResultHeader = 12;

void append_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }

std::uint32_t read_u32(const std::string& in, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

[[noreturn]] void worker_main(const WorkerPool::Task& task, int requests, int results) {
  while (true) {
    std::uint32_t number = 0;
    if (!read_all(requests, reinterpret_cast<char*>(&number), sizeof number)) ::_exit(0);  // parent closed: done
    std::uint32_t status = 0;
    std::string text;
    try {
      text = task(number);
    } catch (const std::exception& e) {
      status = 1;
      text = e.what();
    } catch (...) {
      status = 1;
      text = "unknown error";
    }
    std::string message;
    append_u32(message, number);
    append_u32(message, status);
    append_u32(message, static_cast<std::uint32_t>(text.size()));
    message += text;
    if (!write_all(results, message.data(), message.size())) ::_exit(1);
  }
}

}  // namespace

WorkerPool::WorkerPool(int worker_count, const Task& task) {
  std::fflush(nullptr);  // nothing buffered may be written twice
  for (int w = 0; w < worker_count; ++w) {
    try {
      start_worker(task);
    } catch (...) {
      stop(SIGKILL);  // no destructor runs for a pool that was never made
      throw;
    }
  }
}

void WorkerPool::start_worker(const Task& task) {
  int down[2], up[2];
  if (::pipe(down) != 0) throw EnvironmentError("cannot create a pipe for a worker (" + errno_text() + ")");
  if (::pipe(up) != 0) {
    const std::string reason = errno_text();
    ::close(down[0]);
    ::close(down[1]);
    throw EnvironmentError("cannot create a pipe for a worker (" + reason + ")");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string reason = errno_text();
    for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
    throw EnvironmentError("cannot start a worker process (" + reason + ")");
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed parent leaves no workers behind
    if (::getppid() != parent) ::_exit(1);
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGPIPE, SIG_DFL);
    for (const Worker& other : workers_) {
      ::close(other.requests);
      ::close(other.results);
    }
    ::close(down[1]);
    ::close(up[0]);
    worker_main(task, down[0], up[1]);
  }
  ::close(down[0]);
  ::close(up[1]);
  workers_.push_back({pid, down[1], up[0], -1, {}});
}

WorkerPool::~WorkerPool() { stop(SIGKILL); }

void WorkerPool::send(size_t w, std::uint32_t task) {
  Worker& worker = workers_[w];
  if (!write_all(worker.requests, reinterpret_cast<const char*>(&task), sizeof task))
    throw EnvironmentError("worker process " + std::to_string(worker.pid) + " stopped taking work (" + errno_text() +
                           ")");
  worker.task = task;
}

void WorkerPool::poll_results(int timeout_ms, const std::function<void(const TaskResult&)>& on_result) {
  std::vector<pollfd> fds;
  std::vector<size_t> which;
  for (size_t w = 0; w < workers_.size(); ++w)
    if (busy(w)) {
      fds.push_back({workers_[w].results, POLLIN, 0});
      which.push_back(w);
    }
  if (fds.empty()) return;
  const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) return;
    throw EnvironmentError("poll failed (" + errno_text() + ")");
  }
  for (size_t i = 0; i < fds.size(); ++i) {
    if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    Worker& worker = workers_[which[i]];
    char buffer[1 << 16];
    const ssize_t n = ::read(worker.results, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int status = 0;
      ::waitpid(worker.pid, &status, 0);
      worker.pid = -1;
      throw EnvironmentError("a worker process ended while running item " + std::to_string(worker.task) +
                             (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : ""));
    }
    worker.received.append(buffer, static_cast<size_t>(n));
    while (worker.received.size() >= kResultHeader) {
      const std::uint32_t length = read_u32(worker.received, 8);
      if (worker.received.size() < kResultHeader + length) break;
      TaskResult result;
      result.worker = which[i];
      result.task = read_u32(worker.received, 0);
      result.failed = read_u32(worker.received, 4) != 0;
      result.text = worker.received.substr(kResultHeader, length);
      worker.received.erase(0, kResultHeader + length);
      worker.task = -1;
      on_result(result);
    }
  }
}

void WorkerPool::stop(int kill_signal) {
  for (Worker& worker : workers_) {
    if (worker.requests >= 0) ::close(worker.requests);
    worker.requests = -1;
    if (kill_signal && worker.pid > 0) ::kill(worker.pid, kill_signal);
  }
  for (Worker& worker : workers_) {
    if (worker.pid > 0) ::waitpid(worker.pid, nullptr, 0);
    worker.pid = -1;
    if (worker.results >= 0) ::close(worker.results);
    worker.results = -1;
  }
}

}  // namespace hopsim

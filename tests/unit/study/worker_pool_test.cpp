#include "hopsim/study/worker_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

// Sends tasks 0..count-1 to whichever worker is idle and collects every result by task number.
std::map<std::uint32_t, TaskResult> run_all(WorkerPool& pool, std::uint32_t count,
                                            std::vector<std::uint32_t>* finish_order = nullptr) {
  std::map<std::uint32_t, TaskResult> results;
  std::uint32_t next = 0;
  for (size_t w = 0; w < pool.size() && next < count; ++w) pool.send(w, next++);
  while (results.size() < count) {
    pool.poll_results(1000, [&](const TaskResult& result) {
      EXPECT_FALSE(pool.busy(result.worker));
      if (finish_order) finish_order->push_back(result.task);
      EXPECT_TRUE(results.emplace(result.task, result).second) << "task " << result.task << " came back twice";
      if (next < count) pool.send(result.worker, next++);
    });
  }
  return results;
}

TEST(WorkerPool, EveryTaskRunsInAWorkerAndItsResultComesBackOnce) {
  const pid_t parent = ::getpid();
  WorkerPool pool(3, [](std::uint32_t task) {
    std::this_thread::sleep_for(std::chrono::milliseconds(task % 3));  // finish out of order
    return std::to_string(task * task) + " from " + std::to_string(::getpid());
  });
  ASSERT_EQ(pool.size(), 3u);
  const auto results = run_all(pool, 40);
  ASSERT_EQ(results.size(), 40u);
  std::set<std::string> processes;
  for (const auto& [task, result] : results) {
    EXPECT_FALSE(result.failed);
    const std::string square = std::to_string(task * task) + " from ";
    ASSERT_EQ(result.text.rfind(square, 0), 0u) << result.text;
    const std::string pid = result.text.substr(square.size());
    EXPECT_NE(pid, std::to_string(parent));
    processes.insert(pid);
  }
  EXPECT_GT(processes.size(), 1u) << "one worker ran everything";
  EXPECT_LE(processes.size(), 3u);
}

TEST(WorkerPool, OneWorkerReturnsResultsInTheOrderSent) {
  WorkerPool pool(1, [](std::uint32_t task) { return std::to_string(task); });
  std::vector<std::uint32_t> order;
  run_all(pool, 25, &order);
  ASSERT_EQ(order.size(), 25u);
  for (std::uint32_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

TEST(WorkerPool, ResultsLargerThanAPipeArriveWhole) {
  // Bigger than the pipe's buffer and the pool's read buffer (64 KiB each), and not a multiple of either.
  WorkerPool pool(2, [](std::uint32_t task) { return std::string(300000 + task, static_cast<char>('a' + task)); });
  const auto results = run_all(pool, 4);
  for (const auto& [task, result] : results) {
    ASSERT_EQ(result.text.size(), 300000u + task);
    EXPECT_EQ(result.text.find_first_not_of(static_cast<char>('a' + task)), std::string::npos);
  }
}

TEST(WorkerPool, ATaskThatThrowsIsReportedAndTheWorkerCarriesOn) {
  WorkerPool pool(1, [](std::uint32_t task) -> std::string {
    if (task == 1) throw std::runtime_error("case 1 has no legs");
    return "ok " + std::to_string(task);
  });
  const auto results = run_all(pool, 3);
  EXPECT_FALSE(results.at(0).failed);
  EXPECT_TRUE(results.at(1).failed);
  EXPECT_EQ(results.at(1).text, "case 1 has no legs");
  EXPECT_FALSE(results.at(2).failed);
  EXPECT_EQ(results.at(2).text, "ok 2");
}

TEST(WorkerPool, AWorkerThatDiesIsReportedWithItsTaskAndSignal) {
  WorkerPool pool(2, [](std::uint32_t task) -> std::string {
    if (task == 5) ::raise(SIGKILL);
    return std::to_string(task);
  });
  try {
    run_all(pool, 8);
    FAIL() << "a dead worker went unnoticed";
  } catch (const EnvironmentError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("item 5"), std::string::npos) << message;
    EXPECT_NE(message.find("signal 9"), std::string::npos) << message;
  }
}

TEST(WorkerPool, AWorkerThatExitsIsReportedToo) {
  WorkerPool pool(1, [](std::uint32_t) -> std::string { ::_exit(3); });
  pool.send(0, 0);
  EXPECT_THROW(
      while (true) pool.poll_results(1000, [](const TaskResult&) { FAIL() << "a result from an exited worker"; }),
      EnvironmentError);
}

// Task 0 tells the worker's process id; the others sleep this long (ms) and say "done".
WorkerPool::Task pid_then_sleep(int sleep_ms) {
  return [sleep_ms](std::uint32_t task) {
    if (task == 0) return std::to_string(::getpid());
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
    return std::string("done");
  };
}

pid_t worker_pid(WorkerPool& pool) {
  pool.send(0, 0);
  std::string text;
  while (text.empty()) pool.poll_results(1000, [&](const TaskResult& result) { text = result.text; });
  return static_cast<pid_t>(std::stol(text));
}

bool reaped(pid_t pid) { return ::kill(pid, 0) == -1 && errno == ESRCH; }

TEST(WorkerPool, WorkersIgnoreInterruptsAndStopLetsThemFinish) {
  WorkerPool pool(1, pid_then_sleep(200));
  const pid_t pid = worker_pid(pool);
  pool.send(0, 1);
  ASSERT_EQ(::kill(pid, SIGINT), 0);  // a Ctrl-C reaches the whole process group: the pool's owner decides
  std::string text;
  while (text.empty()) pool.poll_results(1000, [&](const TaskResult& result) { text = result.text; });
  EXPECT_EQ(text, "done");
  pool.stop();
  EXPECT_TRUE(reaped(pid));
}

TEST(WorkerPool, TheDestructorKillsBusyWorkersAndReapsThem) {
  pid_t pid = 0;
  {
    WorkerPool pool(1, pid_then_sleep(600000));
    pid = worker_pid(pool);
    pool.send(0, 1);
    EXPECT_TRUE(pool.busy(0));
    pool.poll_results(10, [](const TaskResult&) { FAIL() << "a result from a sleeping worker"; });
  }
  EXPECT_TRUE(reaped(pid));
}

}  // namespace
}  // namespace hopsim

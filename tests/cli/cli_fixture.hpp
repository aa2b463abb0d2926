// A fixture for the programs as a user meets them: each test runs in its own
// temporary directory; bad input must exit 2 with one line and write nothing.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

extern char** environ;

namespace hopsim {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

// Runs a HopSim program in a fresh temporary directory and captures what it says.
class ProgramCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_directory("hopsim_cli");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  Result run(const std::string& args, const std::string& program = "monopod") {
    std::string command = "cd '" + dir_.string() + "' && '" + test::program(program) + "' " + args +
                          " > stdout.txt 2> stderr.txt";
    int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / "stdout.txt");
    r.err = slurp(dir_ / "stderr.txt");
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return r;
  }

  // Bad input: exit 2, one line on stderr naming the problem, no output file.
  void expect_rejected(const std::string& args, const std::string& names, const std::string& program = "monopod") {
    Result r = run(args + " --csv out.csv --summary-json out.json", program);
    EXPECT_EQ(r.exit_code, 2) << program << " " << args << "\n" << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.csv")) << args;
    EXPECT_FALSE(fs::exists(dir_ / "out.json")) << args;
    EXPECT_TRUE(r.out.empty()) << r.out;
    fs::remove(dir_ / "out.csv");  // so one failure does not cascade into the next case
    fs::remove(dir_ / "out.json");
  }

  // Starts `program args...`, waits until `ready` holds (at most a minute: a
  // loaded machine or a sanitizer build may take seconds to produce its first
  // output), lets it run for `run_for` more, sends `signal_number`, and returns
  // its exit code (-1 if it did not exit normally).
  static int interrupt_after(const std::string& program, std::vector<std::string> args,
                             std::chrono::milliseconds run_for, int signal_number,
                             const std::function<bool()>& ready = [] { return true; }) {
    const std::string exe = test::program(program);
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (!ready() && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(run_for);
    ::kill(pid, signal_number);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

}  // namespace hopsim

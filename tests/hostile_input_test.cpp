// The two hostile inputs of issue 22 through the real binary, for `plan` and `order`: refused within
// seconds with exit code 3, one line naming the limit, and the output folder left as it was; and a
// long plan stopped by SIGINT exits 130 without committing anything.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

class HostileInput : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("hostile");
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  }
  void expect_limit(const std::string& command, const std::string& input, const std::string& reason) {
    const fs::path out = dir / ("out-" + command);
    fs::create_directories(out);
    std::ofstream(out / "keep.txt") << "user data";
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_aisketch({command, input, "-o", out.string(), "--quiet"});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 3) << command << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_LT(seconds, 10.0) << command;
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1) << "only keep.txt";
  }
};

std::string svg(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200mm\" height=\"200mm\" viewBox=\"0 0 2000 2000\">" +
         body + "</svg>";
}

// One path of `n` tiny random cubic segments, about 16 bytes each.
std::string random_cubics(int n) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> d(-9, 9);
  std::string p = "M1000 1000";
  for (int i = 0; i < n; ++i) {
    p += " c";
    for (int k = 0; k < 6; ++k) p += std::to_string(d(rng)) + (k < 5 ? " " : "");
  }
  return svg("<path fill=\"none\" stroke=\"black\" d=\"" + p + "\"/>");
}

}  // namespace

TEST_F(HostileInput, HundredThousandNestedGroupsAreRefusedByPlanAndOrder) {
  std::string body;
  for (int i = 0; i < 100'000; ++i) body += "<g>";
  body += "<path d=\"M0 0 L10 10\"/>";
  for (int i = 0; i < 100'000; ++i) body += "</g>";
  const std::string input = write("nested.svg", svg(body));
  expect_limit("plan", input, "nest deeper than the limit of 256");
  expect_limit("order", input, "nest deeper than the limit of 256");
}

TEST_F(HostileInput, TwoHundredThousandTinyCubicsAreRefusedByPlanAndOrder) {
  const std::string input = write("cubics.svg", random_cubics(200'000));
  expect_limit("plan", input, "exceeds the limit of 300000");
  expect_limit("order", input, "exceeds the limit of 300000");
}

TEST_F(HostileInput, APlanStoppedBySigintExitsWith130AndCommitsNothing) {
  // Large enough to plan for many seconds (about 100,000 points), within every limit.
  const std::string input = write("long.svg", random_cubics(20'000));
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "user data";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin = testing::aisketch_binary();
    freopen("/dev/null", "w", stderr);
    execl(bin.c_str(), bin.c_str(), "plan", input.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"keep.txt"});
}

}  // namespace aisketch

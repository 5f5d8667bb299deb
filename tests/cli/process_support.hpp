#pragma once
// Running a real executable from a test: its exit code and everything it printed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace skyglass::test {

struct ProcessResult {
  int exit_code;
  std::string output;  ///< stdout + stderr
};

/// Runs `executable args` with stdout and stderr into `log`.
inline ProcessResult run_process(const std::string& executable, const std::string& args,
                                 const std::filesystem::path& log) {
  const std::string cmd = executable + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream f(log);
  std::stringstream ss;
  ss << f.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

/// A fresh folder under the temp directory named after the running test.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace skyglass::test

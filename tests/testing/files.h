// Files for tests: a fresh temporary folder that removes itself, and whole-file reading.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace asip::test {

/// The whole file as bytes; "" when it is missing or unreadable (tests compare it, or check
/// that an output was not left behind).
inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The name of the running gtest test as a file name: a parameterised test's "Name/N" gives
/// "Name_N".
inline std::string TestName() {
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

/// A folder under the system's temporary folder named `name` and the process id, empty when
/// the object is made (what an earlier run left there is removed) and removed with its contents
/// when it goes. The process id keeps programs that run at the same time apart (ctest -j runs
/// each test in its own process); tests that run one after another in one program may share a
/// name.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// The path of `name` in the folder.
  std::string File(const std::string& name) const { return (path_ / name).string(); }

  /// Writes `bytes` to `name` in the folder (replacing it) and returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path_ / name, std::ios::binary) << bytes;
    return File(name);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace asip::test

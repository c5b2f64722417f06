// Runs the asip program (ASIP_BIN, set by the CLI tests' build) with its output captured in a
// test's temporary folder, as a user meets it: exit status, stdout, stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "testing/files.h"

namespace asip::test {

struct ProgramResult {
  int status = -1;  ///< exit status, -1 when the program did not exit normally
  std::string out, err;
};

/// `asip ARGS` with stdin from /dev/null; stdout and stderr go through files in dir.
inline ProgramResult RunAsip(const std::string& args, const TempDir& dir) {
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  const std::string cmd =
      std::string(ASIP_BIN) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

}  // namespace asip::test

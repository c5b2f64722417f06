// Shared pieces of the libFuzzer targets: a private scratch folder for loaders that read
// files, and the check that a rejected input got a one-line InputError and nothing else.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "formats/json_util.h"

namespace asip::fuzz {

/// A folder of this process (removed at exit), for targets whose loader takes a path.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    const char* shm = "/dev/shm";
    std::string tmpl =
        (std::filesystem::is_directory(shm) ? std::string(shm)
                                            : std::filesystem::temp_directory_path().string()) +
        "/asip_fuzz_XXXXXX";
    if (!mkdtemp(tmpl.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::atexit([] { std::filesystem::remove_all(ScratchDir()); });
    return std::filesystem::path(tmpl);
  }();
  return dir;
}

/// Writes bytes to a file of the scratch folder and returns its path.
inline std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (ScratchDir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

/// Runs `load`; an InputError must be one line that starts with the file name (or with
/// `other_file`, when given). Any other exception escapes and libFuzzer reports it as a crash
/// (the program would not print a one-line error naming the file).
template <typename F>
void ExpectCleanResult(const std::string& file, F&& load, const std::string& other_file = "") {
  try {
    load();
  } catch (const InputError& e) {
    const std::string_view msg = e.what();
    const bool named = msg.rfind(file + ": ", 0) == 0 ||
                       (!other_file.empty() && msg.rfind(other_file + ": ", 0) == 0);
    if (msg.find('\n') != std::string_view::npos || !named) {
      std::fprintf(stderr, "InputError not one line naming %s: %s\n", file.c_str(), e.what());
      std::abort();
    }
  }
}

}  // namespace asip::fuzz

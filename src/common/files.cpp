// Whole-file reading with a size limit and atomic writing (see files.h).
#include "common/files.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "common/error.h"

namespace asip {

std::string ReadFileText(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw FileError(fmt::format("{}: no such file", path));
  if (fs::is_directory(st)) throw FileError(fmt::format("{}: is a directory, not a file", path));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputBytes) {
    throw InputError(fmt::format("{}: file is {:.0f} MB, larger than the {} MB limit", path,
                                 size / 1e6, kMaxInputBytes >> 20));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(fmt::format("{}: empty file", path));
  }
  return text;
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (fs::is_directory(target)) {
    throw FileError(fmt::format("{}: is a directory, cannot write a file there", path));
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) {
    throw FileError(fmt::format("{}: cannot write: folder {} does not exist", path, dir.string()));
  }
  std::random_device rd;
  const fs::path tmp = dir / fmt::format(".{}.tmp{:08x}", target.filename().string(), rd());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw FileError(fmt::format("{}: write failed: {}", path, std::strerror(errno)));
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw FileError(fmt::format("{}: cannot write: {}", path, ec.message()));
  }
}

}  // namespace asip

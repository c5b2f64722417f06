// Reading whole input files under a size limit, and writing output files atomically
// (temporary file in the same folder + rename), so that no half-written file is ever left.
#pragma once

#include <cstddef>
#include <string>

namespace asip {

/// Largest input file read, bytes.
constexpr size_t kMaxInputBytes = 64u << 20;

/// Reads a whole file; throws FileError for a missing file, a directory or an unreadable
/// file, and InputError for an empty file or one over kMaxInputBytes.
std::string ReadFileText(const std::string& path);

/// Writes content to path through a temporary file in the same folder and a rename; throws
/// FileError when the folder is missing or the write fails (the temporary file is removed).
void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace asip

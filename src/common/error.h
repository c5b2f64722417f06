// The error type of bad input and the text helpers of its one-line messages. Every layer
// that reads a file or a user's value throws InputError; the CLI prints its message as is.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace asip {

/// Bad input: the message is one line, "FILE: PLACE: what is wrong".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input where the file system refuses: a missing file or folder, a directory where a
/// file is expected, a file that cannot be opened, written or renamed into place. An
/// InputError too, so every handler of bad input takes it; the Python module raises it as
/// OSError and other input errors as ValueError.
class FileError : public InputError {
 public:
  using InputError::InputError;
};

/// `s` fit for a one-line message: control characters escaped (\n, \t, \xNN) and at most
/// `max_chars` bytes kept (then "..."). For text from the input: keys, values, file names.
std::string Printable(std::string_view s, size_t max_chars = 60);

}  // namespace asip

// The text of the exception a call throws, so that a test states the exact message it expects:
// EXPECT_EQ(ErrorText<InputError>([&] { Load(...); }), "file.json: walls[3]: ...").
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace asip::test {

/// What `f()` throws as an `E`: its what(), or "(no error)" when `f` returns. An exception of
/// another type passes through (and fails the test).
template <class E, class F>
std::string ErrorText(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

/// ErrorText, and a test failure when the message is more than one line (the command line
/// prints each refusal as one line).
template <class E, class F>
std::string OneLineErrorText(F&& f) {
  const std::string text = ErrorText<E>(std::forward<F>(f));
  EXPECT_EQ(text.find('\n'), std::string::npos) << "not one line: " << text;
  return text;
}

}  // namespace asip::test

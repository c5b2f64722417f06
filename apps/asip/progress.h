// Progress of long commands (bench, simulate): a bar with an ETA on a terminal, plain
// rate-limited lines in logs and pipes, nothing when quiet.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

namespace asip {

/// Settings of a ProgressBar beyond its title, total and stream; the defaults suit a person.
struct ProgressOptions {
  double line_interval_s = 2.0;   ///< plain lines (not a terminal): at most one per this, s
  double bar_interval_s = 0.1;    ///< terminal: redraws at most this often, s
  int terminal = -1;              ///< 1: draw a bar, 0: plain lines, -1: bar when isatty(out)
  int width = 0;                  ///< terminal width in columns; 0: asked of the terminal (80)
  std::function<double()> now_s;  ///< clock in s (tests); empty: std::chrono::steady_clock
};

/// Progress of a long job on a stream (stderr by default): a bar with ETA when the stream is a
/// terminal, one plain line per update (rate-limited) otherwise, nothing when quiet.
class ProgressBar {
 public:
  ProgressBar(std::string title, std::size_t total, bool quiet, std::FILE* out = stderr);
  ProgressBar(std::string title, std::size_t total, bool quiet, std::FILE* out,
              ProgressOptions options);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(std::size_t done, std::string_view note = {});  // thread-safe
  void Finish();  // final line; also called by the destructor if not yet called

 private:
  std::string Line(bool final) const;  // the text of one line (no line end)
  void Write(bool final);

  std::string title_;
  std::size_t total_ = 0;
  bool quiet_ = false;
  std::FILE* out_ = nullptr;
  ProgressOptions options_;
  bool bar_ = false;  // drawing a bar (terminal)
  std::mutex mutex_;
  double start_s_ = 0.0, last_write_s_ = 0.0;
  std::size_t done_ = 0;
  std::string note_;
  bool written_ = false, finished_ = false;
};

/// A duration as "m:ss", or "h:mm:ss" from one hour on; "--:--" for a negative or non-finite
/// one (unknown).
std::string FormatDuration(double seconds);

}  // namespace asip

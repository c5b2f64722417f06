// Progress bars and lines (see progress.h).
#include "progress.h"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace asip {
namespace {

double SteadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int TerminalWidth(std::FILE* out) {
  winsize ws{};
  if (ioctl(fileno(out), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

// The note on one line: line breaks and tabs become spaces.
std::string OneLine(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return out;
}

}  // namespace

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressBar::ProgressBar(std::string title, std::size_t total, bool quiet, std::FILE* out)
    : ProgressBar(std::move(title), total, quiet, out, ProgressOptions{}) {}

ProgressBar::ProgressBar(std::string title, std::size_t total, bool quiet, std::FILE* out,
                         ProgressOptions options)
    : title_(std::move(title)),
      total_(total),
      quiet_(quiet || out == nullptr),
      out_(out),
      options_(std::move(options)) {
  if (!options_.now_s) options_.now_s = SteadyNow;
  if (!quiet_) {
    bar_ = options_.terminal == 1 || (options_.terminal < 0 && isatty(fileno(out_)) == 1);
    if (bar_ && options_.width <= 0) options_.width = TerminalWidth(out_);
  }
  start_s_ = options_.now_s();
}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(std::size_t done, std::string_view note) {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  done_ = done;
  note_ = OneLine(note);
  const double now = options_.now_s();
  const double interval = bar_ ? options_.bar_interval_s : options_.line_interval_s;
  // The first update, the last one and then one per interval are written.
  if (!written_ || done_ >= total_ || now - last_write_s_ >= interval) Write(false);
}

void ProgressBar::Finish() {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  Write(true);
}

std::string ProgressBar::Line(bool final) const {
  const double elapsed = options_.now_s() - start_s_;
  const std::string count = fmt::format("{}/{}", done_, total_);
  if (final) {  // the note of the last update is not repeated
    return done_ >= total_
               ? fmt::format("{}: {} done in {}", title_, count, FormatDuration(elapsed))
               : fmt::format("{}: stopped at {} after {}", title_, count, FormatDuration(elapsed));
  }
  const std::size_t done = std::min(done_, total_);
  const double frac = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const double eta =
      done > 0 ? elapsed * static_cast<double>(total_ - done) / static_cast<double>(done) : -1;
  std::string line;
  if (bar_) {  // compact, to fit a terminal line
    const int cells = 20;
    const int full = static_cast<int>(std::floor(frac * cells));
    line = fmt::format("{} [{}{}] {} {:3.0f}% ETA {}, elapsed {}", title_, std::string(full, '#'),
                       std::string(cells - full, '.'), count, 100 * frac, FormatDuration(eta),
                       FormatDuration(elapsed));
  } else {
    line = fmt::format("{}: {} ({:.0f} %), {} elapsed, ETA {}", title_, count, 100 * frac,
                       FormatDuration(elapsed), FormatDuration(eta));
  }
  if (!note_.empty()) line += " - " + note_;
  return line;
}

void ProgressBar::Write(bool final) {
  std::string line = Line(final);
  if (bar_) {
    // Redrawn in place: back to the line start, the text cut to the width, the rest cleared.
    const size_t width = static_cast<size_t>(std::max(options_.width - 1, 10));
    if (line.size() > width) line.resize(width);
    std::fprintf(out_, "\r%s\x1b[K%s", line.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
  written_ = true;
  last_write_s_ = options_.now_s();
}

}  // namespace asip

// Progress output: the plain lines of a log (format, ETA, rate limit, final line), quiet mode,
// the terminal bar drawn in place, the destructor's final line, and whole lines from threads.
#include "progress.h"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>
#include <vector>

namespace asip {
namespace {

// Everything written to a temporary file, read back.
class Capture {
 public:
  Capture() : f_(std::tmpfile()) {}
  ~Capture() { std::fclose(f_); }
  std::FILE* file() { return f_; }
  std::string Text() {
    std::fflush(f_);
    std::rewind(f_);
    std::string s;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f_)) > 0) s.append(buf, n);
    return s;
  }

 private:
  std::FILE* f_;
};

std::vector<std::string> Lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Plain lines with a clock the test sets.
struct Clocked {
  double t = 0.0;
  ProgressOptions Options(int terminal = 0) {
    ProgressOptions o;
    o.terminal = terminal;
    o.width = 72;
    o.now_s = [this] { return t; };
    return o;
  }
};

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(FormatDuration(0), "0:00");
  EXPECT_EQ(FormatDuration(65.4), "1:05");
  EXPECT_EQ(FormatDuration(599.6), "10:00");
  EXPECT_EQ(FormatDuration(3600), "1:00:00");
  EXPECT_EQ(FormatDuration(3725), "1:02:05");
  EXPECT_EQ(FormatDuration(-1), "--:--");
  EXPECT_EQ(FormatDuration(1.0 / 0.0), "--:--");
}

TEST(Progress, PlainLinesAreRateLimitedWithEtaAndAFinalLine) {
  Capture cap;
  Clocked clock;
  {
    ProgressBar bar("bench", 4, false, cap.file(), clock.Options());
    clock.t = 1.0;
    bar.Update(1, "first\nplan");  // the first update is written
    clock.t = 1.5;
    bar.Update(2, "dropped");  // under line_interval_s (2 s) after the last line
    clock.t = 3.0;
    bar.Update(3, "third");  // 2 s after the last line
    clock.t = 3.5;
    bar.Update(4);  // the last is always written
    clock.t = 4.0;
    bar.Finish();
    bar.Update(4, "after finish");  // ignored
  }                                 // the destructor writes nothing more
  const auto lines = Lines(cap.Text());
  ASSERT_EQ(lines.size(), 4u) << cap.Text();
  EXPECT_EQ(lines[0], "bench: 1/4 (25 %), 0:01 elapsed, ETA 0:03 - first plan");
  EXPECT_EQ(lines[1], "bench: 3/4 (75 %), 0:03 elapsed, ETA 0:01 - third");
  EXPECT_EQ(lines[2], "bench: 4/4 (100 %), 0:04 elapsed, ETA 0:00");
  EXPECT_EQ(lines[3], "bench: 4/4 done in 0:04");
}

TEST(Progress, EtaIsUnknownBeforeAnythingIsDone) {
  Capture cap;
  Clocked clock;
  ProgressBar bar("sim", 10, false, cap.file(), clock.Options());
  clock.t = 7.0;
  bar.Update(0, "taking off");
  EXPECT_EQ(Lines(cap.Text()).at(0), "sim: 0/10 (0 %), 0:07 elapsed, ETA --:-- - taking off");
}

TEST(Progress, QuietWritesNothing) {
  Capture cap;
  {
    ProgressBar bar("bench", 3, true, cap.file());
    bar.Update(1, "x");
    bar.Update(3);
    bar.Finish();
  }
  {
    ProgressBar bar("bench", 3, true, cap.file());  // not finished: the destructor is quiet too
    bar.Update(2);
  }
  EXPECT_EQ(cap.Text(), "");
}

TEST(Progress, DestructorFinishesAnInterruptedJob) {
  Capture cap;
  Clocked clock;
  {
    ProgressBar bar("bench", 5, false, cap.file(), clock.Options());
    clock.t = 2.0;
    bar.Update(2);
    clock.t = 65.0;
  }
  const auto lines = Lines(cap.Text());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "bench: stopped at 2/5 after 1:05");
}

TEST(Progress, TerminalBarIsRedrawnInPlace) {
  Capture cap;
  Clocked clock;
  {
    ProgressBar bar("tsp", 4, false, cap.file(), clock.Options(1));
    clock.t = 1.0;
    bar.Update(1, "a note far too long to fit the seventy-two columns of this terminal at all");
    clock.t = 1.01;
    bar.Update(2);  // within bar_interval_s: not drawn
    clock.t = 2.0;
    bar.Update(4);
  }
  const std::string s = cap.Text();
  // Three drawings (1/4, 4/4, final), each from the line start, clearing what is left.
  EXPECT_EQ(std::count(s.begin(), s.end(), '\r'), 3);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
  EXPECT_EQ(s.back(), '\n');
  EXPECT_NE(s.find("\rtsp [#####...............] 1/4  25% ETA 0:03, elapsed 0:01 - a note"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("\rtsp [####################] 4/4 100% ETA 0:00, elapsed 0:02\x1b[K"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("\rtsp: 4/4 done in 0:02\x1b[K\n"), std::string::npos) << s;
  // Cut to the width (71 columns) so that the terminal never wraps it.
  const size_t first = s.find('\r'), clear = s.find("\x1b[K");
  EXPECT_EQ(clear - first - 1, 71u);
}

TEST(Progress, UpdatesFromThreadsGiveWholeLines) {
  Capture cap;
  ProgressOptions o;
  o.terminal = 0;
  o.line_interval_s = 0.0;  // every update written
  {
    ProgressBar bar("par", 4000, false, cap.file(), o);
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) {
      threads.emplace_back([&bar, k] {
        for (int i = 0; i < 1000; ++i) bar.Update(k * 1000 + i, "thread note");
      });
    }
    for (auto& t : threads) t.join();
  }
  const auto lines = Lines(cap.Text());
  ASSERT_EQ(lines.size(), 4001u);
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    ASSERT_EQ(lines[i].rfind("par: ", 0), 0u) << lines[i];
    ASSERT_NE(lines[i].find(" - thread note"), std::string::npos) << lines[i];
  }
}

}  // namespace
}  // namespace asip

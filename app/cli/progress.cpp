#include "progress.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <ostream>
#include <sstream>

namespace hl::cli {

struct Progress::State {
  std::mutex mutex;
  std::string label;
  std::ostream* err = nullptr;
  bool terminal = false;
  bool quiet = false;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  int last_percent = -1;
  int last_tenth = -1;
  bool drawn = false;  // a terminal line is open

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }

  void update(double f, std::string_view what) {
    std::lock_guard lock(mutex);
    if (quiet || !std::isfinite(f)) return;
    f = std::clamp(f, 0.0, 1.0);
    const int percent = static_cast<int>(f * 100);
    const double t = elapsed();
    std::ostringstream line;
    line << label << ": " << percent << " %";
    if (!what.empty()) line << " (" << what << ")";
    if (terminal) {
      if (percent == last_percent) return;
      last_percent = percent;
      // The estimate needs some work done to mean anything.
      if (f >= 0.02 && f < 1.0 && t >= 1.0) line << ", " << durationText(t * (1.0 - f) / f) << " left";
      *err << "\r" << line.str() << "\x1b[K" << std::flush;  // ESC[K: clear the rest of the old line
      drawn = true;
      return;
    }
    const int tenth = static_cast<int>(f * 10);
    if (tenth == last_tenth) return;
    last_tenth = tenth;
    *err << line.str() << ", " << durationText(t) << " elapsed\n" << std::flush;
  }

  void finish() {
    std::lock_guard lock(mutex);
    if (drawn) *err << "\n" << std::flush;
    drawn = false;
  }
};

Progress::Progress(std::string label, Io io, bool quiet) : s_(std::make_shared<State>()) {
  s_->label = std::move(label);
  s_->err = &io.err;
  s_->terminal = io.terminal;
  s_->quiet = quiet;
}

Progress::~Progress() { done(); }

ProgressFn Progress::fn() const {
  return [s = s_](double f, std::string_view what) { s->update(f, what); };
}

void Progress::done() { s_->finish(); }

std::string durationText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return buf;
}

}  // namespace hl::cli

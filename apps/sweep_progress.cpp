#include "lookout/apps/sweep_progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace lookout::apps {

namespace {

std::string duration(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof(text), "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%lds", s);
  }
  return text;
}

}  // namespace

SweepProgressLine::SweepProgressLine(bool enabled) : enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0) {}

SweepProgressLine::~SweepProgressLine() {
  if (shown_ && terminal_) std::fprintf(stderr, "\n");
}

void SweepProgressLine::update(const experiments::SweepProgress& progress) {
  latest_ = progress;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto every = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (shown_ && now - last_ < every) return;
  last_ = now;
  print(progress, false);
}

void SweepProgressLine::finish() {
  if (enabled_ && (shown_ || !terminal_)) print(latest_, true);
}

void SweepProgressLine::print(const experiments::SweepProgress& p, bool last) {
  const int to_run = p.total - p.skipped;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = "ETA --";
  if (p.done > 0 && p.done < to_run) eta = "ETA " + duration(elapsed / p.done * (to_run - p.done));
  if (p.done >= to_run) eta = "took " + duration(elapsed);
  const int done = p.skipped + p.done;
  std::string skipped = p.skipped > 0 ? ", " + std::to_string(p.skipped) + " done before" : "";
  if (terminal_) {
    const int width = 24;
    const int filled = p.total > 0 ? width * done / p.total : width;
    std::string bar(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(width - filled), '.');
    std::fprintf(stderr, "\r  [%s] %d/%d runs%s, %d failed, %s   ", bar.c_str(), done, p.total, skipped.c_str(),
                 p.failed, eta.c_str());
    if (last) std::fprintf(stderr, "\n");
    shown_ = !last;
  } else {
    std::fprintf(stderr, "sweep: %d/%d runs%s, %d failed, %s\n", done, p.total, skipped.c_str(), p.failed,
                 eta.c_str());
    shown_ = true;
  }
  std::fflush(stderr);
}

}  // namespace lookout::apps

#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace formation {
namespace {

constexpr std::chrono::milliseconds kFirstDrawAfter{1000};  // "the run is longer than a second"
constexpr std::chrono::milliseconds kRedrawEvery{100};      // at most ~10 redraws a second
constexpr int kBarWidth = 30;

void write_stderr(const char* text, std::size_t length) {
  while (length > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, length);
    if (n <= 0) return;  // a broken terminal is no reason to stop the simulation
    text += n;
    length -= static_cast<std::size_t>(n);
  }
}

}  // namespace

bool progress_bar_wanted(bool quiet) { return !quiet && ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(bool enabled, int num_controllers)
    : enabled_(enabled), num_controllers_(std::max(num_controllers, 1)), start_(Clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::begin_controller(int index, const std::string& name) {
  index_ = index;
  std::snprintf(name_, sizeof name_, "%s", name.c_str());
}

void ProgressBar::update(int done, int total) {
  if (!enabled_ || total <= 0) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < kFirstDrawAfter || (drawn_ && now - last_draw_ < kRedrawEvery)) return;
  last_draw_ = now;
  drawn_ = true;

  const double of_controller = static_cast<double>(done) / total;
  const double overall = (index_ + of_controller) / num_controllers_;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double left_s = overall > 0.0 ? elapsed_s * (1.0 - overall) / overall : 0.0;
  char bar[kBarWidth + 1];
  const int filled = std::clamp(static_cast<int>(of_controller * kBarWidth), 0, kBarWidth);
  std::memset(bar, '#', static_cast<std::size_t>(filled));
  std::memset(bar + filled, '.', static_cast<std::size_t>(kBarWidth - filled));
  bar[kBarWidth] = '\0';
  char line[160];
  const int n = std::snprintf(line, sizeof line, "\r%s (%d/%d) [%s] %3.0f%%  %d/%d steps  %.0f s left\033[K",
                              name_, index_ + 1, num_controllers_, bar, 100.0 * of_controller,
                              done, total, left_s);
  if (n > 0) write_stderr(line, std::min(static_cast<std::size_t>(n), sizeof line - 1));
}

void ProgressBar::clear() {
  if (!drawn_) return;
  static const char kErase[] = "\r\033[K";
  write_stderr(kErase, sizeof kErase - 1);
  drawn_ = false;
}

}  // namespace formation

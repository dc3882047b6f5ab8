#pragma once
// The progress bar of `run` on stderr: drawn only when stderr is a terminal, only once
// the run has lasted one second, and redrawn at most every 0.1 s, so short runs and scripts
// (stderr a file or a pipe) see nothing. Fed from RunControl::progress after every step.

#include <chrono>
#include <string>

namespace formation {

class ProgressBar {
 public:
  /// enabled = stderr is a terminal and not --quiet (see progress_bar_wanted).
  ProgressBar(bool enabled, int num_controllers);
  ~ProgressBar();  // clears the line it drew
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Controller `index` (0-based) of the run's `num_controllers` starts.
  void begin_controller(int index, const std::string& name);
  /// After each step: `done` of `total` steps of the current controller. Allocation-free.
  void update(int done, int total);
  /// Erases the bar (before the summary table or an error message is printed).
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  int num_controllers_;
  int index_ = 0;
  char name_[16] = {};
  Clock::time_point start_;
  Clock::time_point last_draw_;
  bool drawn_ = false;
};

/// stderr is a terminal and the user did not ask for --quiet.
bool progress_bar_wanted(bool quiet);

}  // namespace formation

#pragma once
// A progress bar with an ETA on stderr, for long work on a terminal (sweeps, simulations).
// Callers enable it only when stderr is a terminal, so logs and pipes stay clean.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace vmc {

class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string label)
      : enabled_(enabled), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

  /// fraction_done in [0, 1]; detail replaces the percentage (e.g. "12/25 points"). The first
  /// update at 100 % ends the line; later ones (a caller reporting the end twice) print nothing.
  void update(double fraction_done, const std::string& detail = "") const {
    if (!enabled_ || finished_) return;
    const double done = std::clamp(fraction_done, 0.0, 1.0);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int width = 30, filled = static_cast<int>(width * done);
    const std::string what = detail.empty() ? std::to_string(static_cast<int>(100.0 * done + 0.5)) + "%" : detail;
    std::fprintf(stderr, "\r%s [%s%s] %s, %s ", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), what.c_str(), timeText(done, elapsed).c_str());
    if (done >= 1.0) std::fprintf(stderr, "\n"), finished_ = true;
  }

  /// "ETA 12 s" while running; "ETA --" before anything is done (no rate to extrapolate yet);
  /// "done in 3 s" at the end.
  static std::string timeText(double done, double elapsed_s) {
    char text[64];
    if (done >= 1.0) std::snprintf(text, sizeof text, "done in %.0f s", elapsed_s);
    else if (done <= 0.0) std::snprintf(text, sizeof text, "ETA --");
    else std::snprintf(text, sizeof text, "ETA %.0f s", elapsed_s * (1.0 - done) / done);
    return text;
  }

 private:
  bool enabled_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  mutable bool finished_ = false;
};

}  // namespace vmc

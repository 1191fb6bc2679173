// Progress bar drawing on stderr with carriage returns (stdout keeps the results).
#include "rubble/app/progress_bar.hpp"

#include <algorithm>
#include <cstdio>

namespace rubble::app {

void ProgressBar::update(double fraction, double sim_time, double end_time, double steps_per_second) {
    constexpr int width = 30;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int filled = static_cast<int>(fraction * width);
    char bar[width + 1];
    for (int k = 0; k < width; ++k) bar[k] = k < filled ? '=' : (k == filled ? '>' : ' ');
    bar[width] = '\0';
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int eta = fraction > 0.0 ? static_cast<int>(elapsed * (1.0 - fraction) / fraction) : 0;
    std::fprintf(stderr, "\r[%s] %5.1f%%  t = %.4g / %.4g s  %.0f steps/s  ETA %02d:%02d ", bar, 100.0 * fraction, sim_time, end_time,
                steps_per_second, eta / 60, eta % 60);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
}

}  // namespace rubble::app

// Terminal progress bar: fraction, simulated time, steps per second and ETA on one rewritten line.
#pragma once

#include <chrono>

namespace rubble::app {

class ProgressBar {
public:
    void update(double fraction, double sim_time, double end_time, double steps_per_second);
    void finish();

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    bool drawn_ = false;
};

}  // namespace rubble::app

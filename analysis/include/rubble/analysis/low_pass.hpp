// FFT low-pass smoothing of a uniformly sampled record (the study's smoothing of the barrier force
// history, PAPER.md §7): the record is extended by its mirror image (so the periodic transform sees
// no jump at the ends), transformed, each component is scaled by the gain below, and the inverse
// transform's first half is the smoothed record. The gain is Gaussian, 2^-(f/f_c)^2: 1/2 at the
// cut-off, and its kernel in time is positive, so a sharp rise (an impact's onset) comes out without
// the overshoot and ringing a brick-wall cut-off gives (Gibbs, 9 %). The mirror is continuous at the
// ends but its slope is not, so within about one cut-off period of either end the smoothed record
// carries that kink's error.
#pragma once

#include <span>
#include <vector>

namespace rubble::analysis {

/// The gain at `frequency`: 2^-(frequency / cutoff_hz)^2.
double lowPassGain(double frequency, double cutoff_hz);

/// Smoothed copy of `samples` taken every `sample_interval` seconds. Throws std::invalid_argument
/// for a non-positive interval or cut-off.
std::vector<double> lowPass(std::span<const double> samples, double sample_interval, double cutoff_hz);

}  // namespace rubble::analysis

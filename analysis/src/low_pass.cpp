// FFT low-pass by even extension and a Gaussian gain (low_pass.hpp).
#include "rubble/analysis/low_pass.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <stdexcept>

namespace rubble::analysis {

double lowPassGain(double frequency, double cutoff_hz) {
    const double x = frequency / cutoff_hz;
    return std::exp2(-x * x);
}

std::vector<double> lowPass(std::span<const double> samples, double sample_interval, double cutoff_hz) {
    if (!(sample_interval > 0.0)) throw std::invalid_argument("low-pass: the sample interval must be positive");
    if (!(cutoff_hz > 0.0)) throw std::invalid_argument("low-pass: the cut-off frequency must be positive");
    const std::size_t n = samples.size();
    if (n < 2) return {samples.begin(), samples.end()};
    // x_0 .. x_{n-1}, x_{n-1} .. x_0: a period of 2n with no jump where it wraps round.
    const std::size_t m = 2 * n;
    std::vector<double> extended(m);
    for (std::size_t k = 0; k < n; ++k) extended[k] = extended[m - 1 - k] = samples[k];
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, extended);
    // Bin k holds frequency k / (m dt) (and its mirror m - k, the negative frequency).
    const double bin_hz = 1.0 / (static_cast<double>(m) * sample_interval);
    for (std::size_t k = 1; k < m; ++k) spectrum[k] *= lowPassGain(static_cast<double>(std::min(k, m - k)) * bin_hz, cutoff_hz);
    std::vector<double> back;
    fft.inv(back, spectrum);
    back.resize(n);
    return back;
}

}  // namespace rubble::analysis

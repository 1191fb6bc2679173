// Vulnerability surface V(h, v) by LOESS (Cleveland 1979; Cleveland & Devlin 1988; reference/sampling.md §5):
// at each point a tricube-weighted least-squares polynomial of degree 1 or 2 over the span's nearest cases.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace rubble::analysis {

/// How (h, v) are scaled before distances are measured: not at all, to unit sample standard
/// deviation, or to unit range (h spans 4.9 m and v 11 m/s, so the choice shapes the neighbourhoods).
enum class LoessNormalisation { none, std_dev, range };

/// "none", "std", "range".
std::string_view normalisationName(LoessNormalisation n);
std::optional<LoessNormalisation> normalisationFromName(std::string_view name);

struct LoessOptions {
    double span = 0.5;  ///< fraction alpha of the cases in each neighbourhood; > 1 takes all, d_max scaled by alpha^(1/2)
    int degree = 2;     ///< 1: 1, h, v; 2: also h^2, h v, v^2
    LoessNormalisation normalisation = LoessNormalisation::std_dev;
};

/// The smallest span whose neighbourhoods suffice for `degree` with `cases` cases (leave-one-out fits
/// included: floor(span (cases - 1)) >= terms + 1); infinity when no span does.
double loessMinimumSpan(int degree, std::size_t cases);

class LoessSurface {
public:
    /// Throws std::invalid_argument for sizes that differ, non-finite data, span <= 0, a degree other
    /// than 1 or 2, or a neighbourhood (q = floor(span n) cases, the farthest with weight 0) too small
    /// for the polynomial's terms, with the span that would do.
    LoessSurface(std::span<const double> h, std::span<const double> v, std::span<const double> values,
                 const LoessOptions& options = {});

    /// The local fit at (h, v). Throws FitError if the neighbourhood is degenerate there (e.g. collinear).
    double evaluate(double h, double v) const;

    /// Tricube weight (1 - (d/d_max)^3)^3 of each case for the fit at (h, v), in input order.
    std::vector<double> weights(double h, double v) const;

    /// Root-mean-square leave-one-out error: each case predicted from the others.
    double leaveOneOutRmse() const;

    /// 1 - SS_res / SS_tot of the fitted values at the cases.
    double fittedR2() const;

    std::size_t size() const { return values_.size(); }
    const LoessOptions& options() const { return options_; }
    /// Scale applied to (h, v) before distances (1, 1 for none).
    Eigen::Vector2d scale() const { return scale_; }

private:
    double fitAt(const Eigen::Vector2d& at, std::optional<std::size_t> excluded) const;
    std::vector<double> weightsAt(const Eigen::Vector2d& at, std::optional<std::size_t> excluded) const;

    std::vector<Eigen::Vector2d> points_;  ///< (h, v) divided by scale_
    std::vector<double> values_;
    Eigen::Vector2d scale_{1.0, 1.0};
    LoessOptions options_;
};

/// A regular grid over (h, v): nh x nv nodes from min to max inclusive (defaults: the sampled ranges
/// of Table 5, every 0.1 m and 0.25 m/s).
struct SurfaceGrid {
    double h_min = 1.0, h_max = 5.9;
    int nh = 50;
    double v_min = 1.0, v_max = 12.0;
    int nv = 45;
    double h(int i) const { return nh == 1 ? h_min : h_min + (h_max - h_min) * i / (nh - 1); }
    double v(int j) const { return nv == 1 ? v_min : v_min + (v_max - v_min) * j / (nv - 1); }
};

/// The surface at every grid node, row by row of v: values[j * nh + i] = V(h(i), v(j)).
std::vector<double> evaluateOnGrid(const LoessSurface& surface, const SurfaceGrid& grid);

}  // namespace rubble::analysis

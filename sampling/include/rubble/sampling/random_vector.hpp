// A random vector of independent marginals and the maps between its spaces: physical theta,
// probability u = F(theta) (Eq. 9 inverts it) and standardised z = (theta - mu) / sigma.
#pragma once

#include "rubble/sampling/marginal.hpp"
#include "rubble/sampling/unit_cube.hpp"

#include <vector>

namespace rubble::sampling {

using RandomVector = std::vector<Marginal>;

/// The study's variables (PAPER.md Table 5): v ~ U(1, 12) m/s, h ~ U(1, 5.9) m,
/// rho ~ lognormal(mean 1800 kg/m^3, CoV 0.05).
RandomVector studyVariables();

/// theta_qj = F_j^-1(u_qj) (Eq. 9).
PointMatrix toPhysical(const PointMatrix& u, const RandomVector& x);
/// u_qj = F_j(theta_qj).
PointMatrix toProbability(const PointMatrix& theta, const RandomVector& x);
/// z_qj = (theta_qj - mu_j) / sigma_j.
PointMatrix toStandardised(const PointMatrix& theta, const RandomVector& x);

}  // namespace rubble::sampling

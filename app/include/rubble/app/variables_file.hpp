// The random vector of a sampling run from a TOML table of independent marginals:
//   [[variables]]  name = "v"  distribution = "uniform"    min = 1.0  max = 12.0
//   [[variables]]  name = "rho" distribution = "lognormal" mean = 1800.0  cov = 0.05
//   (distribution "normal": mean, sd). Bad entries are refused naming the file and the key.
#pragma once

#include "rubble/sampling/random_vector.hpp"

#include <string>

namespace rubble::app {

sampling::RandomVector readVariables(const std::string& file);

}  // namespace rubble::app

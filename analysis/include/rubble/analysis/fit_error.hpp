// A curve that the data cannot determine (all V = 0, a single informative point, a singular local fit):
// thrown by the fits with a message that says why and what would make the fit possible.
#pragma once

#include <stdexcept>

namespace rubble::analysis {

struct FitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace rubble::analysis

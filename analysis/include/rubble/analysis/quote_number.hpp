// A number as messages and tables quote it: the shortest form that reads back to the same double.
#pragma once

#include <string>

namespace rubble::analysis {

/// Shortest round-trip decimal form ("0.1", "1e-05"); "nan", "inf", "-inf" for the non-finite.
std::string quoteNumber(double x);

}  // namespace rubble::analysis

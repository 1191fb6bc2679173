// Shortest round-trip formatting by std::to_chars (locale-independent, so files are byte-identical).
#include "rubble/analysis/quote_number.hpp"

#include <charconv>
#include <cmath>

namespace rubble::analysis {

std::string quoteNumber(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
    return std::string(buffer, end);
}

}  // namespace rubble::analysis

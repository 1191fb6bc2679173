// [[variables]] tables -> sampling::RandomVector, validated key by key.
#include "rubble/app/variables_file.hpp"

#include "rubble/app/toml_reader.hpp"

#include <set>
#include <stdexcept>

namespace rubble::app {


sampling::RandomVector readVariables(const std::string& file) {
    const toml::table root = readTomlFile(file);
    TableReader top(&root, "", file);
    sampling::RandomVector x;
    std::set<std::string> names;
    for (TableReader& t : top.tableArray("variables")) {
        const std::string name = t.string("name", "");
        if (name.empty() || !names.insert(name).second)
            t.fail("name", "\"" + name + "\"", "each variable needs a name of its own");
        const std::string family = t.string("distribution", "", {"uniform", "normal", "lognormal"});
        if (family == "uniform") {
            const double lo = t.number("min", 0.0), hi = t.number("max", 0.0);
            if (!t.has("min") || !t.has("max")) t.fail("min", "", "a uniform variable needs min and max");
            if (!(hi > lo)) t.fail("max", formatNumber(hi), "must be greater than min (" + formatNumber(lo) + ")");
            x.push_back(sampling::Marginal::uniform(name, lo, hi));
        } else if (family == "normal") {
            if (!t.has("mean") || !t.has("sd")) t.fail("mean", "", "a normal variable needs mean and sd");
            const double mean = t.number("mean", 0.0), sd = t.number("sd", 0.0, Range::positive());
            x.push_back(sampling::Marginal::normal(name, mean, sd));
        } else if (family == "lognormal") {
            if (!t.has("mean") || !t.has("cov")) t.fail("mean", "", "a lognormal variable needs mean and cov");
            const double mean = t.number("mean", 0.0, Range::positive()), cov = t.number("cov", 0.0, Range::positive());
            x.push_back(sampling::Marginal::lognormalMeanCov(name, mean, cov));
        } else {
            t.fail("distribution", "", "must be one of uniform, normal, lognormal");
        }
        t.finish();
    }
    top.finish();
    if (x.empty()) top.fail("variables", "", "no [[variables]] tables");
    return x;
}

}  // namespace rubble::app

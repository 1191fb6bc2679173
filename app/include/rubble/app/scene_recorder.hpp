// What a scene measures beyond the engine's own series (the building's damage indicators, the
// flume's barrier force, front and deposit): extra timeseries.h5 series every output frame, and a
// summary.json record (plus any files of its own) after the run.
#pragma once

#include "rubble/engine/io/timeseries_writer.hpp"
#include "rubble/engine/simulation.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace rubble::app {

class SceneRecorder {
public:
    virtual ~SceneRecorder() = default;
    /// timeseries.h5 series names, in the order appendRow writes them.
    virtual std::vector<std::string> seriesNames() const = 0;
    /// Their attributes (meaning, units, reference positions).
    virtual void describe(io::TimeseriesWriter& timeseries) const = 0;
    /// Measures the frame into `row`.
    virtual void appendRow(const Scene& scene, const OutputFrame& frame, std::vector<double>& row) = 0;
    /// summary.json's key for finish()'s record.
    virtual std::string summaryKey() const = 0;
    /// After the run: the summary record; may write its own files into the run directory.
    virtual nlohmann::json finish(const Scene& scene, const std::filesystem::path& run_dir) = 0;
};

}  // namespace rubble::app

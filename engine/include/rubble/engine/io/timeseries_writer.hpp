// timeseries.h5: named scalar series (energies, monitors, wall forces) sampled once per output interval.
#pragma once

#include "rubble/engine/io/file_format.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rubble::io {

/// Appends one row of named scalar series per output interval to an HDF5 file: one chunked,
/// extendible 1-D double dataset per series. Names with '/' create nested groups
/// ("energy/kinetic", "walls/floor/force_normal"). Rows are buffered and written in blocks.
/// The root attributes name the format (`format`, kTimeseriesFormat unless the file is another
/// table of series such as flume.h5 or campaign.h5) and the build (file_format.hpp).
/// Written to "<path>.tmp", renamed to <path> by close(). Throws std::runtime_error naming the
/// file when HDF5 fails.
class TimeseriesWriter {
public:
    TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> series_names,
                     std::string_view format = kTimeseriesFormat);
    ~TimeseriesWriter();  // closes (and renames) if close() was not called; never throws
    TimeseriesWriter(const TimeseriesWriter&) = delete;
    TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

    /// One value per series, in the constructor's order; std::invalid_argument if the size differs.
    void append(std::span<const double> row);
    /// Attaches a string attribute `key` = `value` to a series (its meaning, its role in the energy
    /// balance), for readers that label by it; std::invalid_argument for an unknown series.
    void describe(const std::string& series, const std::string& key, const std::string& value);
    /// Writes the buffered rows, closes the file and renames it; later calls do nothing.
    void close();
    std::size_t rows() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubble::io

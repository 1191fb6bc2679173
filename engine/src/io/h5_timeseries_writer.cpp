// TimeseriesWriter on the HDF5 C API: one chunked, unlimited 1-D dataset per series, extended per block.
#include "rubble/engine/io/timeseries_writer.hpp"

#include "rubble/engine/io/atomic_file.hpp"

#include "h5_handle.hpp"
#include "h5_identity.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace rubble::io {
namespace {

/// Rows buffered before a write, and the chunk length of every dataset.
constexpr hsize_t kRowsPerBlock = 512;

}  // namespace

struct TimeseriesWriter::Impl {
    Impl(const std::filesystem::path& final_path, const std::vector<std::string>& series_names)
            : path(final_path), tmp_path(temporaryPath(final_path)), names(series_names), series(series_names.size()),
              file(H5Fcreate(tmp_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose) {
        if (file.get() < 0) throw std::runtime_error("cannot create HDF5 file '" + tmp_path.string() + "'");
        const hsize_t empty = 0, unlimited = H5S_UNLIMITED;
        H5Id space(require(H5Screate_simple(1, &empty, &unlimited), tmp_path, "dataspace"), H5Sclose);
        H5Id chunked(require(H5Pcreate(H5P_DATASET_CREATE), tmp_path, "property list"), H5Pclose);
        require(H5Pset_chunk(chunked.get(), 1, &kRowsPerBlock), tmp_path, "chunk size");
        H5Id nested(require(H5Pcreate(H5P_LINK_CREATE), tmp_path, "property list"), H5Pclose);
        require(H5Pset_create_intermediate_group(nested.get(), 1), tmp_path, "intermediate groups");
        datasets.reserve(series);
        for (const std::string& name : series_names) {
            datasets.emplace_back(require(H5Dcreate2(file.get(), name.c_str(), H5T_IEEE_F64LE, space.get(),
                                                     nested.get(), chunked.get(), H5P_DEFAULT),
                                          tmp_path, "cannot create series '" + name + "'"),
                                  H5Dclose);
        }
    }

    /// Extends every dataset by the pending rows and writes them, one column per series.
    void writePending() {
        const hsize_t count = pending.size() / series;
        if (count == 0) return;
        const hsize_t start = rows_written, extent = rows_written + count;
        H5Id memory(require(H5Screate_simple(1, &count, nullptr), tmp_path, "dataspace"), H5Sclose);
        std::vector<double> column(count);
        for (std::size_t s = 0; s < series; ++s) {
            for (hsize_t r = 0; r < count; ++r) column[r] = pending[r * series + s];
            const hid_t dataset = datasets[s].get();
            require(H5Dset_extent(dataset, &extent), tmp_path, "cannot extend a series");
            H5Id space(require(H5Dget_space(dataset), tmp_path, "dataspace"), H5Sclose);
            require(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
                    tmp_path, "selection");
            require(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT,
                             column.data()),
                    tmp_path, "cannot write a series");
        }
        rows_written += count;
        pending.clear();
    }

    std::filesystem::path path;
    std::filesystem::path tmp_path;
    std::vector<std::string> names;
    std::size_t series;
    std::size_t rows_written = 0;
    std::vector<double> pending;  // rows not yet in the file, row-major
    bool open = true;
    H5Id file;
    std::vector<H5Id> datasets;  // declared after file: closed before it
};

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> series_names,
                                   std::string_view format) {
    if (series_names.empty())
        throw std::invalid_argument("timeseries '" + path.string() + "' needs at least one series");
    for (const std::string& name : series_names) {
        if (name.empty())
            throw std::invalid_argument("timeseries '" + path.string() + "' has a series with an empty name");
    }
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    impl_ = std::make_unique<Impl>(path, series_names);
    writeFileIdentity(impl_->file.get(), format, impl_->tmp_path);
}

TimeseriesWriter::~TimeseriesWriter() {
    try {
        close();
    } catch (...) {  // a destructor must not throw; close() explicitly to see the error
    }
}

void TimeseriesWriter::append(std::span<const double> row) {
    if (!impl_->open) throw std::logic_error("timeseries '" + impl_->path.string() + "' is already closed");
    if (row.size() != impl_->series) {
        throw std::invalid_argument("timeseries '" + impl_->path.string() + "': row has " +
                                    std::to_string(row.size()) + " values for " +
                                    std::to_string(impl_->series) + " series");
    }
    impl_->pending.insert(impl_->pending.end(), row.begin(), row.end());
    if (impl_->pending.size() >= kRowsPerBlock * impl_->series) impl_->writePending();
}

void TimeseriesWriter::describe(const std::string& series, const std::string& key, const std::string& value) {
    const auto it = std::find(impl_->names.begin(), impl_->names.end(), series);
    if (it == impl_->names.end())
        throw std::invalid_argument("timeseries '" + impl_->path.string() + "' has no series '" + series + "'");
    const hid_t dataset = impl_->datasets[static_cast<std::size_t>(it - impl_->names.begin())].get();
    const std::filesystem::path& file = impl_->tmp_path;
    writeStringAttribute(dataset, key.c_str(), value, file);
}

void TimeseriesWriter::close() {
    if (!impl_->open) return;
    impl_->open = false;
    impl_->writePending();
    impl_->datasets.clear();
    require(H5Fclose(impl_->file.release()), impl_->tmp_path, "cannot close the file");
    commitTemporary(impl_->path);
}

std::size_t TimeseriesWriter::rows() const {
    return impl_->rows_written + impl_->pending.size() / impl_->series;
}

}  // namespace rubble::io

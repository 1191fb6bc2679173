// Reading the HDF5 outputs in the test suites: whether a dataset exists, its shape, and a whole
// dataset as doubles.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rubble::test {

/// Whether every group on the path `name` ("a/b/c") and the last link exist in the open file.
inline bool linkExists(hid_t f, const std::string& name) {
    for (std::size_t at = name.find('/');; at = name.find('/', at + 1)) {
        if (H5Lexists(f, name.substr(0, at).c_str(), H5P_DEFAULT) <= 0) return false;
        if (at == std::string::npos) return true;
    }
}

/// Whether `file` holds the dataset (or group) `name`.
inline bool hasDataset(const std::filesystem::path& file, const std::string& name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return false;
    const bool found = linkExists(f, name);
    H5Fclose(f);
    return found;
}

/// The dimensions of the dataset `name` of `file` (empty when the file or the dataset is missing).
inline std::vector<hsize_t> datasetShape(const std::filesystem::path& file, const std::string& name) {
    std::vector<hsize_t> dims;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return dims;
    if (linkExists(f, name)) {
        const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
        const hid_t space = H5Dget_space(d);
        dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
        H5Sget_simple_extent_dims(space, dims.data(), nullptr);
        H5Sclose(space);
        H5Dclose(d);
    }
    H5Fclose(f);
    return dims;
}

/// The dataset `name` of `file` as doubles in row-major order, whatever its shape and number type
/// (empty when the file or the dataset is missing).
inline std::vector<double> readSeries(const std::filesystem::path& file, const std::string& name) {
    std::vector<double> values;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return values;
    if (linkExists(f, name)) {
        const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
        const hid_t space = H5Dget_space(d);
        values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
        H5Sclose(space);
        H5Dclose(d);
    }
    H5Fclose(f);
    return values;
}

}  // namespace rubble::test

// Reading the HDF5 outputs in the test suites: whether a dataset exists, its shape, and a whole
// dataset as doubles.
#pragma once

#include <hdf5.h>

#include <algorithm>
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

/// The scalar string attribute `name` of the object `id` (a file, group or dataset); "" when absent.
inline std::string stringAttribute(hid_t id, const char* name) {
    std::string value;
    if (H5Aexists(id, name) <= 0) return value;
    const hid_t a = H5Aopen(id, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    std::vector<char> text(H5Tget_size(type) + 1, '\0');
    const hid_t memory = H5Tcopy(H5T_C_S1);
    H5Tset_size(memory, text.size());
    if (H5Aread(a, memory, text.data()) >= 0) value = text.data();
    H5Tclose(memory);
    H5Tclose(type);
    H5Aclose(a);
    return value;
}

/// The root string attribute `name` of `file` ("" when the file or the attribute is missing).
inline std::string rootAttribute(const std::filesystem::path& file, const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return "";
    const std::string value = stringAttribute(f, name);
    H5Fclose(f);
    return value;
}

/// Writes a scalar fixed-length string attribute `name` = `value` on the object `id`; false on failure.
inline bool writeStringAttribute(hid_t id, const char* name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<std::size_t>(1, value.size()));
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(id, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const bool written = a >= 0 && H5Awrite(a, type, value.c_str()) >= 0;
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    return written;
}

}  // namespace rubble::test

// Private to the HDF5 writers: an owning HDF5 identifier and a status check that names the file.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

namespace rubble::io {

/// Owns one HDF5 identifier and releases it with the matching H5*close function.
class H5Id {
public:
    H5Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    H5Id(H5Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
    H5Id(const H5Id&) = delete;
    H5Id& operator=(const H5Id&) = delete;
    H5Id& operator=(H5Id&&) = delete;
    ~H5Id() {
        if (id_ >= 0) close_(id_);
    }
    hid_t get() const { return id_; }
    hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

/// Throws std::runtime_error naming the file when an HDF5 call reports failure.
template <class Status>
Status require(Status status, const std::filesystem::path& file, const std::string& what) {
    if (status < 0) throw std::runtime_error("HDF5 error in '" + file.string() + "': " + what);
    return status;
}

}  // namespace rubble::io

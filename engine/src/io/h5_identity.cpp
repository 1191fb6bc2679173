// A file's identity as HDF5 root attributes (h5_identity.hpp).
#include "h5_identity.hpp"
#include "h5_handle.hpp"
#include "rubble/engine/build_info.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace rubble::io {

void writeStringAttribute(hid_t object, const char* name, std::string_view value, const std::filesystem::path& file) {
    const std::string what = std::string("attribute '") + name + "'";
    H5Id type(require(H5Tcopy(H5T_C_S1), file, "string type"), H5Tclose);
    require(H5Tset_size(type.get(), std::max<std::size_t>(1, value.size())), file, "string size");
    require(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), file, "string padding");
    H5Id space(require(H5Screate(H5S_SCALAR), file, "dataspace"), H5Sclose);
    H5Id attribute(require(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), file,
                           "cannot create " + what),
                   H5Aclose);
    const std::string text(value.empty() ? std::string(1, '\0') : std::string(value));
    require(H5Awrite(attribute.get(), type.get(), text.data()), file, "cannot write " + what);
}

void writeFileIdentity(hid_t file, std::string_view format, const std::filesystem::path& path) {
    writeStringAttribute(file, "format", format, path);
    writeStringAttribute(file, "rubble_version", buildInfo().version, path);
    writeStringAttribute(file, "rubble_commit", buildInfo().commit, path);
}

std::string readStringAttribute(hid_t object, const char* name, const std::filesystem::path& file) {
    if (H5Aexists(object, name) <= 0) return "";
    const std::string at = file.string() + ": attribute '" + name + "' ";
    H5Id attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
    if (attribute.get() < 0) throw std::runtime_error(at + "cannot be opened");
    H5Id type(H5Aget_type(attribute.get()), H5Tclose);
    H5Id space(H5Aget_space(attribute.get()), H5Sclose);
    if (type.get() < 0 || space.get() < 0) throw std::runtime_error(at + "cannot be read");
    if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
        throw std::runtime_error(at + "is not a single string");
    std::string value;
    const htri_t variable = H5Tis_variable_str(type.get());
    if (variable < 0) throw std::runtime_error(at + "cannot be read");
    if (variable > 0) {
        H5Id memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory.get(), H5T_VARIABLE);
        char* text = nullptr;
        if (H5Aread(attribute.get(), memory.get(), &text) < 0) throw std::runtime_error(at + "cannot be read");
        if (text != nullptr) value = text;
        H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, &text);
    } else {
        const std::size_t size = H5Tget_size(type.get());
        std::vector<char> text(size + 1, '\0');
        H5Id memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory.get(), size + 1);
        H5Tset_strpad(memory.get(), H5T_STR_NULLTERM);
        if (H5Aread(attribute.get(), memory.get(), text.data()) < 0) throw std::runtime_error(at + "cannot be read");
        value.assign(text.data(), std::strlen(text.data()));
    }
    while (!value.empty() && (value.back() == ' ' || value.back() == '\0')) value.pop_back();
    return value;
}

}  // namespace rubble::io

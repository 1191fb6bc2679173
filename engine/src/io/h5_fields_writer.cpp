// FieldsWriter on the HDF5 C API: one group of particle datasets per snapshot, indexed by an XDMF 3 file.
#include "rubble/engine/io/fields_writer.hpp"

#include "rubble/engine/io/atomic_file.hpp"

#include "h5_handle.hpp"

#include <array>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rubble::io {
namespace {

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double),
              "positions are written as contiguous n x 3 doubles");

std::string snapshotName(std::size_t index) {
    std::array<char, 32> name{};
    std::snprintf(name.data(), name.size(), "snapshot_%06zu", index);
    return name.data();
}

/// What the .xdmf needs to know about one snapshot.
struct SnapshotInfo {
    double time;
    std::size_t particles;
    bool has_angular_velocity;
};

}  // namespace

struct FieldsWriter::Impl {
    Impl(const std::filesystem::path& h5, const std::filesystem::path& xdmf)
            : h5_path(h5), xdmf_path(xdmf), tmp_path(temporaryPath(h5)),
              file(H5Fcreate(tmp_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose) {
        if (file.get() < 0) throw std::runtime_error("cannot create HDF5 file '" + tmp_path.string() + "'");
    }

    /// Writes a dataset of the given shape; `data` holds the values in memory type `memory_type`.
    void writeDataset(hid_t group, const char* name, hid_t file_type, hid_t memory_type,
                      std::span<const hsize_t> shape, const void* data) const {
        H5Id space(require(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), tmp_path,
                           "dataspace"),
                   H5Sclose);
        H5Id dataset(require(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                        H5P_DEFAULT),
                             tmp_path, std::string("cannot create dataset '") + name + "'"),
                     H5Dclose);
        if (shape[0] == 0) return;  // nothing to write, and an empty span may hold a null pointer
        require(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), tmp_path,
                std::string("cannot write dataset '") + name + "'");
    }

    void writeVectors(hid_t group, const char* name, std::span<const Eigen::Vector3d> values) const {
        const std::array<hsize_t, 2> shape{values.size(), 3};
        writeDataset(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, shape, values.data());
    }

    void writeTime(hid_t group, double time) const {
        H5Id space(require(H5Screate(H5S_SCALAR), tmp_path, "dataspace"), H5Sclose);
        H5Id attribute(
                require(H5Acreate2(group, "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        tmp_path, "cannot create attribute 'time'"),
                H5Aclose);
        require(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &time), tmp_path,
                "cannot write attribute 'time'");
    }

    /// XDMF 3 temporal collection of Polyvertex grids; HDF5 paths relative to the .xdmf's folder.
    std::string xdmf() const {
        const std::string h5_name =
                std::filesystem::absolute(h5_path)
                        .lexically_relative(std::filesystem::absolute(xdmf_path).parent_path())
                        .generic_string();
        std::ostringstream out;
        out.precision(17);
        out << "<?xml version=\"1.0\" ?>\n"
            << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
            << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t i = 0; i < snapshots.size(); ++i) {
            const SnapshotInfo& snapshot = snapshots[i];
            const std::string group = h5_name + ":/" + snapshotName(i) + "/";
            const std::string n = std::to_string(snapshot.particles);
            const auto item = [&](const std::string& dimensions, const char* type, int precision,
                                  const char* dataset) {
                out << "          <DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << type
                    << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << group << dataset
                    << "</DataItem>\n";
            };
            const auto attribute = [&](const char* name, const char* kind, const std::string& dimensions,
                                       const char* type, int precision) {
                out << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind
                    << "\" Center=\"Node\">\n";
                item(dimensions, type, precision, name);
                out << "        </Attribute>\n";
            };
            out << "      <Grid Name=\"" << snapshotName(i) << "\" GridType=\"Uniform\">\n"
                << "        <Time Value=\"" << snapshot.time << "\"/>\n"
                << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
                << "\" NodesPerElement=\"1\"/>\n"
                << "        <Geometry GeometryType=\"XYZ\">\n";
            item(n + " 3", "Float", 8, "position");
            out << "        </Geometry>\n";
            attribute("velocity", "Vector", n + " 3", "Float", 8);
            if (snapshot.has_angular_velocity) attribute("angular_velocity", "Vector", n + " 3", "Float", 8);
            attribute("radius", "Scalar", n, "Float", 8);
            attribute("id", "Scalar", n, "UInt", 4);
            out << "      </Grid>\n";
        }
        out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
        return out.str();
    }

    std::filesystem::path h5_path;
    std::filesystem::path xdmf_path;
    std::filesystem::path tmp_path;
    std::vector<SnapshotInfo> snapshots;
    bool open = true;
    H5Id file;
};

FieldsWriter::FieldsWriter(const std::filesystem::path& h5_path, const std::filesystem::path& xdmf_path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    impl_ = std::make_unique<Impl>(h5_path, xdmf_path);
}

FieldsWriter::~FieldsWriter() {
    try {
        close();
    } catch (...) {  // a destructor must not throw; close() explicitly to see the error
    }
}

void FieldsWriter::writeParticles(double time, std::span<const Eigen::Vector3d> position,
                                  std::span<const Eigen::Vector3d> velocity,
                                  std::span<const Eigen::Vector3d> angular_velocity,
                                  std::span<const double> radius, std::span<const std::uint32_t> id) {
    Impl& impl = *impl_;
    if (!impl.open) throw std::logic_error("fields '" + impl.h5_path.string() + "' are already closed");
    const std::size_t n = position.size();
    if (velocity.size() != n || radius.size() != n || id.size() != n ||
        (!angular_velocity.empty() && angular_velocity.size() != n)) {
        throw std::invalid_argument("fields '" + impl.h5_path.string() +
                                    "': snapshot arrays differ in length from the " + std::to_string(n) +
                                    " positions");
    }
    const std::string name = snapshotName(impl.snapshots.size());
    H5Id group(require(H5Gcreate2(impl.file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       impl.tmp_path, "cannot create group '" + name + "'"),
               H5Gclose);
    impl.writeTime(group.get(), time);
    impl.writeVectors(group.get(), "position", position);
    impl.writeVectors(group.get(), "velocity", velocity);
    if (!angular_velocity.empty()) impl.writeVectors(group.get(), "angular_velocity", angular_velocity);
    const std::array<hsize_t, 1> shape{n};
    impl.writeDataset(group.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, shape, radius.data());
    impl.writeDataset(group.get(), "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, shape, id.data());
    impl.snapshots.push_back({time, n, !angular_velocity.empty()});
}

void FieldsWriter::close() {
    Impl& impl = *impl_;
    if (!impl.open) return;
    impl.open = false;
    require(H5Fclose(impl.file.release()), impl.tmp_path, "cannot close the file");
    commitTemporary(impl.h5_path);
    writeFileAtomically(impl.xdmf_path, impl.xdmf());
}

std::size_t FieldsWriter::snapshots() const { return impl_->snapshots.size(); }

}  // namespace rubble::io

// FieldsWriter on the HDF5 C API: one group per snapshot (particles, mesh/), indexed by an XDMF 3 file;
// von Mises stress sqrt(3 J2), pressure -tr(sigma)/3 of the alive elements for display.
#include "rubble/engine/io/fields_writer.hpp"
#include "rubble/engine/io/file_format.hpp"

#include "rubble/engine/io/atomic_file.hpp"

#include "h5_handle.hpp"
#include "h5_identity.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <ranges>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rubble::io {
namespace {

using Hex = std::array<std::uint32_t, 8>;
using Beam = std::array<std::uint32_t, 2>;
using Stress = std::array<double, 6>;

/// Rows of a dataset: a scalar type gives n values, a fixed-size row of N scalars gives n x N.
template <class V>
struct Row {
    using Scalar = V;
    static constexpr std::size_t columns = 0;
};
template <class T, std::size_t N>
struct Row<std::array<T, N>> {
    using Scalar = T;
    static constexpr std::size_t columns = N;
};
template <>
struct Row<Eigen::Vector3d> {
    using Scalar = double;
    static constexpr std::size_t columns = 3;
};

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double) && sizeof(Hex) == 8 * sizeof(std::uint32_t) &&
                      sizeof(Beam) == 2 * sizeof(std::uint32_t) && sizeof(Stress) == 6 * sizeof(double),
              "rows are written as contiguous n x N arrays");

/// File and memory HDF5 types of a scalar type.
template <class T>
std::pair<hid_t, hid_t> h5Types() {
    if constexpr (std::is_same_v<T, double>) {
        return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
        return {H5T_STD_U32LE, H5T_NATIVE_UINT32};
    } else {
        static_assert(std::is_same_v<T, std::uint8_t>);
        return {H5T_STD_U8LE, H5T_NATIVE_UINT8};
    }
}

std::string snapshotName(std::size_t index) {
    std::array<char, 32> name{};
    std::snprintf(name.data(), name.size(), "snapshot_%06zu", index);
    return name.data();
}

/// sigma_vm = sqrt(3 J2) of a Cauchy stress xx yy zz xy yz zx.
double vonMises(const Stress& s) {
    const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
    return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

/// What the .xdmf needs to know about one snapshot.
struct SnapshotInfo {
    double time;
    bool has_particles = false;
    std::size_t particles = 0;
    bool has_angular_velocity = false;
    bool has_mesh = false;
    std::size_t nodes = 0, hexahedra_alive = 0, beams_alive = 0;
};

/// The .xdmf text: DataItems point at "<h5>:<dataset>".
class XdmfText {
public:
    explicit XdmfText(std::string h5) : h5_(std::move(h5)) { out_.precision(17); }

    std::ostringstream& out() { return out_; }

    void item(const std::string& indent, const std::string& dimensions, const char* type, int precision,
              const std::string& dataset) {
        out_ << indent << "<DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << type
             << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5_ << ":" << dataset
             << "</DataItem>\n";
    }

    void attribute(const std::string& indent, const char* name, const char* kind, const char* center,
                   const std::string& dimensions, const char* type, int precision, const std::string& dataset) {
        out_ << indent << "<Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\""
             << center << "\">\n";
        item(indent + "  ", dimensions, type, precision, dataset);
        out_ << indent << "</Attribute>\n";
    }

    void geometry(const std::string& indent, std::size_t nodes, const std::string& dataset) {
        out_ << indent << "<Geometry GeometryType=\"XYZ\">\n";
        item(indent + "  ", std::to_string(nodes) + " 3", "Float", 8, dataset);
        out_ << indent << "</Geometry>\n";
    }

    void topology(const std::string& indent, const char* type, std::size_t cells, std::size_t nodes_per_cell,
                  const std::string& dataset) {
        out_ << indent << "<Topology TopologyType=\"" << type << "\" NumberOfElements=\"" << cells << "\"";
        if (nodes_per_cell == 2) out_ << " NodesPerElement=\"2\"";
        out_ << ">\n";
        item(indent + "  ", std::to_string(cells) + " " + std::to_string(nodes_per_cell), "UInt", 4, dataset);
        out_ << indent << "</Topology>\n";
    }

    std::string text() const { return out_.str(); }

private:
    std::string h5_;
    std::ostringstream out_;
};

/// Polyvertex grid of one snapshot's particles; `group` is "/snapshot_NNNNNN/".
void particleGrid(XdmfText& x, const std::string& indent, const std::string& name, const std::string& group,
                  const SnapshotInfo& snapshot, bool with_time) {
    const std::string in = indent + "  ", n = std::to_string(snapshot.particles);
    x.out() << indent << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n";
    if (with_time) x.out() << in << "<Time Value=\"" << snapshot.time << "\"/>\n";
    x.out() << in << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
            << "\" NodesPerElement=\"1\"/>\n";
    x.geometry(in, snapshot.particles, group + "position");
    x.attribute(in, "velocity", "Vector", "Node", n + " 3", "Float", 8, group + "velocity");
    if (snapshot.has_angular_velocity)
        x.attribute(in, "angular_velocity", "Vector", "Node", n + " 3", "Float", 8, group + "angular_velocity");
    x.attribute(in, "radius", "Scalar", "Node", n, "Float", 8, group + "radius");
    x.attribute(in, "id", "Scalar", "Node", n, "UInt", 4, group + "id");
    x.out() << indent << "</Grid>\n";
}

/// Hexahedron grid of the alive elements and Polyline grid of the alive beams, both on the mesh's
/// node datasets; `mesh` is "/snapshot_NNNNNN/mesh/". A part with no alive cells is left out.
void meshGrids(XdmfText& x, const std::string& indent, const std::string& mesh, const SnapshotInfo& snapshot) {
    const std::string in = indent + "  ", n = std::to_string(snapshot.nodes);
    const auto nodeAttributes = [&] {
        x.geometry(in, snapshot.nodes, mesh + "position");
        x.attribute(in, "displacement", "Vector", "Node", n + " 3", "Float", 8, mesh + "displacement");
        x.attribute(in, "velocity", "Vector", "Node", n + " 3", "Float", 8, mesh + "velocity");
    };
    if (snapshot.hexahedra_alive > 0) {
        const std::string e = std::to_string(snapshot.hexahedra_alive);
        x.out() << indent << "<Grid Name=\"hexahedra\" GridType=\"Uniform\">\n";
        x.topology(in, "Hexahedron", snapshot.hexahedra_alive, 8, mesh + "hexahedra_alive");
        nodeAttributes();
        x.attribute(in, "stress", "Tensor6", "Cell", e + " 6", "Float", 8, mesh + "stress_alive");
        x.attribute(in, "von_mises", "Scalar", "Cell", e, "Float", 8, mesh + "von_mises_alive");
        x.attribute(in, "pressure", "Scalar", "Cell", e, "Float", 8, mesh + "pressure_alive");
        x.attribute(in, "plastic_strain", "Scalar", "Cell", e, "Float", 8, mesh + "plastic_strain_alive");
        x.attribute(in, "damage", "Scalar", "Cell", e, "Float", 8, mesh + "damage_alive");
        x.attribute(in, "element_id", "Scalar", "Cell", e, "UInt", 4, mesh + "element_id_alive");
        x.out() << indent << "</Grid>\n";
    }
    if (snapshot.beams_alive > 0) {
        const std::string b = std::to_string(snapshot.beams_alive);
        x.out() << indent << "<Grid Name=\"beams\" GridType=\"Uniform\">\n";
        x.topology(in, "Polyline", snapshot.beams_alive, 2, mesh + "beams_alive");
        nodeAttributes();
        x.attribute(in, "axial_force", "Scalar", "Cell", b, "Float", 8, mesh + "beam_axial_force_alive");
        x.attribute(in, "beam_id", "Scalar", "Cell", b, "UInt", 4, mesh + "beam_id_alive");
        x.out() << indent << "</Grid>\n";
    }
}

}  // namespace

struct FieldsWriter::Impl {
    Impl(const std::filesystem::path& h5, const std::filesystem::path& xdmf)
            : h5_path(h5), xdmf_path(xdmf), tmp_path(temporaryPath(h5)),
              file(H5Fcreate(tmp_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose) {
        if (file.get() < 0) throw std::runtime_error("cannot create HDF5 file '" + tmp_path.string() + "'");
        writeFileIdentity(file.get(), kFieldsFormat, tmp_path);
    }

    void requireOpen() const {
        if (!open) throw std::logic_error("fields '" + h5_path.string() + "' are already closed");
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

    /// Writes a contiguous range as a dataset of n values or n x N (Row<value type>).
    template <std::ranges::contiguous_range Range>
    void write(hid_t group, const char* name, const Range& values) const {
        using Value = Row<std::ranges::range_value_t<Range>>;
        const auto [file_type, memory_type] = h5Types<typename Value::Scalar>();
        const hsize_t rows = std::ranges::size(values);
        if constexpr (Value::columns == 0) {
            const std::array<hsize_t, 1> shape{rows};
            writeDataset(group, name, file_type, memory_type, shape, std::ranges::data(values));
        } else {
            const std::array<hsize_t, 2> shape{rows, Value::columns};
            writeDataset(group, name, file_type, memory_type, shape, std::ranges::data(values));
        }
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

    /// The latest snapshot at `time` that lacks the part `has` (opened), or a new one (created, with
    /// its time attribute) when there is none; returns its index and group.
    std::pair<std::size_t, H5Id> snapshotFor(double time, bool SnapshotInfo::*has) {
        for (std::size_t i = snapshots.size(); i-- > 0;) {
            if (snapshots[i].time != time || snapshots[i].*has) continue;
            const std::string name = snapshotName(i);
            return {i, H5Id(require(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), tmp_path,
                                    "cannot open group '" + name + "'"),
                            H5Gclose)};
        }
        const std::size_t index = snapshots.size();
        const std::string name = snapshotName(index);
        H5Id group(require(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           tmp_path, "cannot create group '" + name + "'"),
                   H5Gclose);
        writeTime(group.get(), time);
        snapshots.push_back({time});
        return {index, std::move(group)};
    }

    /// std::invalid_argument unless `field` holds `expected` entries (one per `per`).
    void requireSize(const char* field, std::size_t size, std::size_t expected, const char* per) const {
        if (size == expected) return;
        throw std::invalid_argument("fields '" + h5_path.string() + "': mesh." + field + " holds " +
                                    std::to_string(size) + " entries, expected " + std::to_string(expected) +
                                    " (one per " + per + ")");
    }

    /// std::invalid_argument when some cell of `field` names a node beyond the `nodes` given.
    template <std::size_t N>
    void requireNodes(const char* field, std::span<const std::array<std::uint32_t, N>> cells,
                      std::size_t nodes) const {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            for (const std::uint32_t node : cells[c]) {
                if (node >= nodes) {
                    throw std::invalid_argument("fields '" + h5_path.string() + "': mesh." + field + "[" +
                                                std::to_string(c) + "] names node " + std::to_string(node) +
                                                " of " + std::to_string(nodes));
                }
            }
        }
    }

    /// XDMF 3 temporal collection; HDF5 paths relative to the .xdmf's folder. Without mesh data each
    /// step is a Polyvertex grid, with it each step is a spatial collection of particles and mesh.
    std::string xdmf() const {
        const std::string h5_name =
                std::filesystem::absolute(h5_path)
                        .lexically_relative(std::filesystem::absolute(xdmf_path).parent_path())
                        .generic_string();
        bool any_mesh = false;
        for (const SnapshotInfo& snapshot : snapshots) any_mesh = any_mesh || snapshot.has_mesh;
        XdmfText x(h5_name);
        x.out() << "<?xml version=\"1.0\" ?>\n"
                << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
                << "    <Grid Name=\"" << (any_mesh ? "fields" : "particles")
                << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t i = 0; i < snapshots.size(); ++i) {
            const SnapshotInfo& snapshot = snapshots[i];
            const std::string name = snapshotName(i), group = "/" + name + "/";
            if (!any_mesh) {
                particleGrid(x, "      ", name, group, snapshot, true);
                continue;
            }
            x.out() << "      <Grid Name=\"" << name
                    << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
                    << "        <Time Value=\"" << snapshot.time << "\"/>\n";
            if (snapshot.has_particles) particleGrid(x, "        ", "particles", group, snapshot, false);
            if (snapshot.has_mesh) meshGrids(x, "        ", group + "mesh/", snapshot);
            x.out() << "      </Grid>\n";
        }
        x.out() << "    </Grid>\n  </Domain>\n</Xdmf>\n";
        return x.text();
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
    impl.requireOpen();
    const std::size_t n = position.size();
    if (velocity.size() != n || radius.size() != n || id.size() != n ||
        (!angular_velocity.empty() && angular_velocity.size() != n)) {
        throw std::invalid_argument("fields '" + impl.h5_path.string() +
                                    "': snapshot arrays differ in length from the " + std::to_string(n) +
                                    " positions");
    }
    const auto [index, group] = impl.snapshotFor(time, &SnapshotInfo::has_particles);
    impl.write(group.get(), "position", position);
    impl.write(group.get(), "velocity", velocity);
    if (!angular_velocity.empty()) impl.write(group.get(), "angular_velocity", angular_velocity);
    impl.write(group.get(), "radius", radius);
    impl.write(group.get(), "id", id);
    SnapshotInfo& snapshot = impl.snapshots[index];
    snapshot.has_particles = true;
    snapshot.particles = n;
    snapshot.has_angular_velocity = !angular_velocity.empty();
}

void FieldsWriter::writeMesh(double time, const MeshFields& mesh) {
    Impl& impl = *impl_;
    impl.requireOpen();
    const std::size_t nodes = mesh.position.size(), elements = mesh.hexahedra.size(), beams = mesh.beams.size();
    impl.requireSize("displacement", mesh.displacement.size(), nodes, "node");
    impl.requireSize("velocity", mesh.velocity.size(), nodes, "node");
    impl.requireSize("alive", mesh.alive.size(), elements, "hexahedron");
    impl.requireSize("stress", mesh.stress.size(), elements, "hexahedron");
    impl.requireSize("plastic_strain", mesh.plastic_strain.size(), elements, "hexahedron");
    impl.requireSize("damage", mesh.damage.size(), elements, "hexahedron");
    impl.requireSize("beam_alive", mesh.beam_alive.size(), beams, "beam");
    impl.requireSize("beam_axial_force", mesh.beam_axial_force.size(), beams, "beam");
    impl.requireNodes("hexahedra", mesh.hexahedra, nodes);
    impl.requireNodes("beams", mesh.beams, nodes);

    const auto [index, snapshot_group] = impl.snapshotFor(time, &SnapshotInfo::has_mesh);
    const H5Id group(require(H5Gcreate2(snapshot_group.get(), "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                             impl.tmp_path, "cannot create group '" + snapshotName(index) + "/mesh'"),
                     H5Gclose);
    const hid_t g = group.get();
    impl.write(g, "position", mesh.position);
    impl.write(g, "displacement", mesh.displacement);
    impl.write(g, "velocity", mesh.velocity);
    impl.write(g, "hexahedra", mesh.hexahedra);
    impl.write(g, "alive", mesh.alive);
    impl.write(g, "stress", mesh.stress);
    impl.write(g, "plastic_strain", mesh.plastic_strain);
    impl.write(g, "damage", mesh.damage);

    std::vector<Hex> hexahedra;
    std::vector<Stress> stress;
    std::vector<double> von_mises, pressure, plastic_strain, damage;
    std::vector<std::uint32_t> element_id;
    for (std::size_t e = 0; e < elements; ++e) {
        if (mesh.alive[e] == 0) continue;
        const Stress& s = mesh.stress[e];
        hexahedra.push_back(mesh.hexahedra[e]);
        stress.push_back(s);
        von_mises.push_back(vonMises(s));
        pressure.push_back(-(s[0] + s[1] + s[2]) / 3.0);
        plastic_strain.push_back(mesh.plastic_strain[e]);
        damage.push_back(mesh.damage[e]);
        element_id.push_back(static_cast<std::uint32_t>(e));
    }
    impl.write(g, "hexahedra_alive", hexahedra);
    impl.write(g, "stress_alive", stress);
    impl.write(g, "von_mises_alive", von_mises);
    impl.write(g, "pressure_alive", pressure);
    impl.write(g, "plastic_strain_alive", plastic_strain);
    impl.write(g, "damage_alive", damage);
    impl.write(g, "element_id_alive", element_id);

    std::vector<Beam> beams_alive;
    std::vector<double> axial_force;
    std::vector<std::uint32_t> beam_id;
    if (beams > 0) {
        impl.write(g, "beams", mesh.beams);
        impl.write(g, "beam_alive", mesh.beam_alive);
        impl.write(g, "beam_axial_force", mesh.beam_axial_force);
        for (std::size_t b = 0; b < beams; ++b) {
            if (mesh.beam_alive[b] == 0) continue;
            beams_alive.push_back(mesh.beams[b]);
            axial_force.push_back(mesh.beam_axial_force[b]);
            beam_id.push_back(static_cast<std::uint32_t>(b));
        }
        impl.write(g, "beams_alive", beams_alive);
        impl.write(g, "beam_axial_force_alive", axial_force);
        impl.write(g, "beam_id_alive", beam_id);
    }

    SnapshotInfo& snapshot = impl.snapshots[index];
    snapshot.has_mesh = true;
    snapshot.nodes = nodes;
    snapshot.hexahedra_alive = hexahedra.size();
    snapshot.beams_alive = beams_alive.size();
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

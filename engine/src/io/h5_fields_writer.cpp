// FieldsWriter on the HDF5 C API: one group per snapshot (particles, their forces and contacts,
// walls/, mesh/), indexed by an XDMF 3 file; von Mises stress sqrt(3 J2), pressure -tr(sigma)/3 and
// the full stress tensor of the alive elements for display.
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
using Tensor = std::array<double, 9>;
using Triangle = std::array<std::uint32_t, 3>;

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
                      sizeof(Beam) == 2 * sizeof(std::uint32_t) && sizeof(Stress) == 6 * sizeof(double) &&
                      sizeof(Tensor) == 9 * sizeof(double) && sizeof(Triangle) == 3 * sizeof(std::uint32_t),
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

/// The full symmetric tensor, row by row (xx xy xz yx yy yz zx zy zz), of a stress xx yy zz xy yz zx.
Tensor fullTensor(const Stress& s) { return {s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2]}; }

/// `text` with the five XML special characters escaped, for attribute values.
std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

/// One wall of a snapshot, for the .xdmf.
struct WallInfo {
    std::string name;
    std::size_t vertices = 0, triangles = 0;
};

/// What the .xdmf needs to know about one snapshot.
struct SnapshotInfo {
    double time;
    bool has_particles = false;
    std::size_t particles = 0;
    bool has_angular_velocity = false;
    bool has_forces = false;
    bool has_contacts = false;
    std::size_t contacts = 0;
    bool has_walls = false;
    std::vector<WallInfo> walls{};
    bool has_mesh = false;
    std::size_t nodes = 0, hexahedra_alive = 0, hexahedra_eroded = 0, beams_alive = 0;
    bool has_energy_density = false;

    /// Whether the step needs a spatial collection (more than the particles' grid).
    bool collection() const { return has_mesh || has_contacts || has_walls; }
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
        if (nodes_per_cell <= 2) out_ << " NodesPerElement=\"" << nodes_per_cell << "\"";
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
    x.topology(in, "Polyvertex", snapshot.particles, 1, group + "polyvertex");
    x.geometry(in, snapshot.particles, group + "position");
    x.attribute(in, "velocity", "Vector", "Node", n + " 3", "Float", 8, group + "velocity");
    if (snapshot.has_angular_velocity)
        x.attribute(in, "angular_velocity", "Vector", "Node", n + " 3", "Float", 8, group + "angular_velocity");
    x.attribute(in, "radius", "Scalar", "Node", n, "Float", 8, group + "radius");
    x.attribute(in, "id", "Scalar", "Node", n, "UInt", 4, group + "id");
    if (snapshot.has_forces) {
        x.attribute(in, "force", "Vector", "Node", n + " 3", "Float", 8, group + "force");
        x.attribute(in, "torque", "Vector", "Node", n + " 3", "Float", 8, group + "torque");
    }
    x.out() << indent << "</Grid>\n";
}

/// Polyline grid of the contact pairs on the particle positions, and a Triangle grid per wall.
void contactAndWallGrids(XdmfText& x, const std::string& indent, const std::string& group,
                         const SnapshotInfo& snapshot) {
    const std::string in = indent + "  ";
    if (snapshot.has_contacts && snapshot.has_particles && snapshot.contacts > 0) {
        x.out() << indent << "<Grid Name=\"contacts\" GridType=\"Uniform\">\n";
        x.topology(in, "Polyline", snapshot.contacts, 2, group + "contacts");
        x.geometry(in, snapshot.particles, group + "position");
        x.attribute(in, "normal_force", "Scalar", "Cell", std::to_string(snapshot.contacts), "Float", 8,
                    group + "contact_normal_force");
        x.out() << indent << "</Grid>\n";
    }
    for (std::size_t w = 0; w < snapshot.walls.size(); ++w) {
        const WallInfo& wall = snapshot.walls[w];
        if (wall.triangles == 0) continue;
        const std::string at = group + "walls/wall_" + std::to_string(w) + "/";
        x.out() << indent << "<Grid Name=\"" << xmlEscaped(wall.name) << "\" GridType=\"Uniform\">\n";
        x.topology(in, "Triangle", wall.triangles, 3, at + "triangles");
        x.geometry(in, wall.vertices, at + "vertices");
        x.out() << indent << "</Grid>\n";
    }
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
        x.attribute(in, "stress", "Tensor", "Cell", e + " 9", "Float", 8, mesh + "stress_tensor_alive");
        x.attribute(in, "von_mises", "Scalar", "Cell", e, "Float", 8, mesh + "von_mises_alive");
        x.attribute(in, "pressure", "Scalar", "Cell", e, "Float", 8, mesh + "pressure_alive");
        x.attribute(in, "plastic_strain", "Scalar", "Cell", e, "Float", 8, mesh + "plastic_strain_alive");
        x.attribute(in, "damage", "Scalar", "Cell", e, "Float", 8, mesh + "damage_alive");
        x.attribute(in, "element_id", "Scalar", "Cell", e, "UInt", 4, mesh + "element_id_alive");
        if (snapshot.has_energy_density) {
            x.attribute(in, "internal_energy_density", "Scalar", "Cell", e, "Float", 8, mesh + "internal_energy_density_alive");
            x.attribute(in, "hourglass_energy_density", "Scalar", "Cell", e, "Float", 8, mesh + "hourglass_energy_density_alive");
        }
        x.out() << indent << "</Grid>\n";
    }
    if (snapshot.hexahedra_eroded > 0) {
        const std::string e = std::to_string(snapshot.hexahedra_eroded);
        x.out() << indent << "<Grid Name=\"eroded\" GridType=\"Uniform\">\n";
        x.topology(in, "Hexahedron", snapshot.hexahedra_eroded, 8, mesh + "hexahedra_eroded");
        nodeAttributes();
        x.attribute(in, "element_id", "Scalar", "Cell", e, "UInt", 4, mesh + "element_id_eroded");
        x.attribute(in, "damage", "Scalar", "Cell", e, "Float", 8, mesh + "damage_eroded");
        x.attribute(in, "plastic_strain", "Scalar", "Cell", e, "Float", 8, mesh + "plastic_strain_eroded");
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

    /// The latest snapshot at `time` with particles (opened), for the parts that go with them; the
    /// part `has` must not be there yet. std::logic_error otherwise, naming `what`.
    std::pair<std::size_t, H5Id> particlesAt(double time, bool SnapshotInfo::*has, const char* what) {
        for (std::size_t i = snapshots.size(); i-- > 0;) {
            if (snapshots[i].time != time || !snapshots[i].has_particles) continue;
            if (snapshots[i].*has)
                throw std::logic_error("fields '" + h5_path.string() + "': " + what + " written twice at t = " +
                                       std::to_string(time));
            const std::string name = snapshotName(i);
            return {i, H5Id(require(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), tmp_path,
                                    "cannot open group '" + name + "'"),
                            H5Gclose)};
        }
        throw std::logic_error("fields '" + h5_path.string() + "': " + what + " at t = " + std::to_string(time) +
                               " before the particles they belong to");
    }

    H5Id createGroup(hid_t parent, const std::string& name) const {
        return H5Id(require(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), tmp_path,
                            "cannot create group '" + name + "'"),
                    H5Gclose);
    }

    void writeName(hid_t group, const std::string& name) const {
        H5Id type(require(H5Tcopy(H5T_C_S1), tmp_path, "string type"), H5Tclose);
        require(H5Tset_size(type.get(), name.size() + 1), tmp_path, "string type");
        H5Id space(require(H5Screate(H5S_SCALAR), tmp_path, "dataspace"), H5Sclose);
        H5Id attribute(require(H5Acreate2(group, "name", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), tmp_path,
                               "cannot create attribute 'name'"),
                       H5Aclose);
        require(H5Awrite(attribute.get(), type.get(), name.c_str()), tmp_path, "cannot write attribute 'name'");
    }

    /// std::invalid_argument unless `field` holds `expected` entries (one per `per`).
    void requireSize(const std::string& field, std::size_t size, std::size_t expected, const char* per) const {
        if (size == expected) return;
        throw std::invalid_argument("fields '" + h5_path.string() + "': " + field + " holds " +
                                    std::to_string(size) + " entries, expected " + std::to_string(expected) +
                                    " (one per " + per + ")");
    }

    /// std::invalid_argument when some cell of `field` names a node beyond the `nodes` given.
    template <std::size_t N>
    void requireNodes(const std::string& field, std::span<const std::array<std::uint32_t, N>> cells,
                      std::size_t nodes) const {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            for (const std::uint32_t node : cells[c]) {
                if (node >= nodes) {
                    throw std::invalid_argument("fields '" + h5_path.string() + "': " + field + "[" +
                                                std::to_string(c) + "] names node " + std::to_string(node) +
                                                " of " + std::to_string(nodes));
                }
            }
        }
    }

    /// XDMF 3 temporal collection; HDF5 paths relative to the .xdmf's folder. With particles alone each
    /// step is a Polyvertex grid, else each step is a spatial collection of particles, contacts,
    /// walls and mesh.
    std::string xdmf() const {
        const std::string h5_name =
                std::filesystem::absolute(h5_path)
                        .lexically_relative(std::filesystem::absolute(xdmf_path).parent_path())
                        .generic_string();
        bool any_collection = false;
        for (const SnapshotInfo& snapshot : snapshots) any_collection = any_collection || snapshot.collection();
        XdmfText x(h5_name);
        x.out() << "<?xml version=\"1.0\" ?>\n"
                << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
                << "    <Grid Name=\"" << (any_collection ? "fields" : "particles")
                << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t i = 0; i < snapshots.size(); ++i) {
            const SnapshotInfo& snapshot = snapshots[i];
            const std::string name = snapshotName(i), group = "/" + name + "/";
            if (!any_collection) {
                particleGrid(x, "      ", name, group, snapshot, true);
                continue;
            }
            x.out() << "      <Grid Name=\"" << name
                    << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
                    << "        <Time Value=\"" << snapshot.time << "\"/>\n";
            if (snapshot.has_particles) particleGrid(x, "        ", "particles", group, snapshot, false);
            contactAndWallGrids(x, "        ", group, snapshot);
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
    std::vector<std::array<std::uint32_t, 1>> polyvertex(n);
    for (std::size_t i = 0; i < n; ++i) polyvertex[i] = {static_cast<std::uint32_t>(i)};
    impl.write(group.get(), "polyvertex", polyvertex);
    SnapshotInfo& snapshot = impl.snapshots[index];
    snapshot.has_particles = true;
    snapshot.particles = n;
    snapshot.has_angular_velocity = !angular_velocity.empty();
}

void FieldsWriter::writeMesh(double time, const MeshFields& mesh) {
    Impl& impl = *impl_;
    impl.requireOpen();
    const std::size_t nodes = mesh.position.size(), elements = mesh.hexahedra.size(), beams = mesh.beams.size();
    impl.requireSize("mesh.displacement", mesh.displacement.size(), nodes, "node");
    impl.requireSize("mesh.velocity", mesh.velocity.size(), nodes, "node");
    impl.requireSize("mesh.alive", mesh.alive.size(), elements, "hexahedron");
    impl.requireSize("mesh.stress", mesh.stress.size(), elements, "hexahedron");
    impl.requireSize("mesh.plastic_strain", mesh.plastic_strain.size(), elements, "hexahedron");
    impl.requireSize("mesh.damage", mesh.damage.size(), elements, "hexahedron");
    const bool densities = !mesh.internal_density.empty();
    if (densities) {
        impl.requireSize("mesh.internal_density", mesh.internal_density.size(), elements, "hexahedron");
        impl.requireSize("mesh.hourglass_density", mesh.hourglass_density.size(), elements, "hexahedron");
    }
    impl.requireSize("mesh.beam_alive", mesh.beam_alive.size(), beams, "beam");
    impl.requireSize("mesh.beam_axial_force", mesh.beam_axial_force.size(), beams, "beam");
    impl.requireNodes("mesh.hexahedra", mesh.hexahedra, nodes);
    impl.requireNodes("mesh.beams", mesh.beams, nodes);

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
    std::vector<Tensor> stress;
    std::vector<double> von_mises, pressure, plastic_strain, damage, internal_density, hourglass_density;
    std::vector<std::uint32_t> element_id;
    for (std::size_t e = 0; e < elements; ++e) {
        if (mesh.alive[e] == 0) continue;
        const Stress& s = mesh.stress[e];
        hexahedra.push_back(mesh.hexahedra[e]);
        stress.push_back(fullTensor(s));
        von_mises.push_back(vonMises(s));
        pressure.push_back(-(s[0] + s[1] + s[2]) / 3.0);
        plastic_strain.push_back(mesh.plastic_strain[e]);
        damage.push_back(mesh.damage[e]);
        element_id.push_back(static_cast<std::uint32_t>(e));
        if (densities) {
            internal_density.push_back(mesh.internal_density[e]);
            hourglass_density.push_back(mesh.hourglass_density[e]);
        }
    }
    impl.write(g, "hexahedra_alive", hexahedra);
    impl.write(g, "stress_tensor_alive", stress);
    impl.write(g, "von_mises_alive", von_mises);
    impl.write(g, "pressure_alive", pressure);
    impl.write(g, "plastic_strain_alive", plastic_strain);
    impl.write(g, "damage_alive", damage);
    impl.write(g, "element_id_alive", element_id);
    if (densities) {
        impl.write(g, "internal_energy_density_alive", internal_density);
        impl.write(g, "hourglass_energy_density_alive", hourglass_density);
    }

    std::size_t eroded_count = 0;
    if (mesh.eroded) {
        std::vector<std::uint8_t> eroded(elements);
        std::vector<Hex> eroded_hexahedra;
        std::vector<double> eroded_damage, eroded_plastic_strain;
        std::vector<std::uint32_t> eroded_id;
        for (std::size_t e = 0; e < elements; ++e) {
            eroded[e] = mesh.alive[e] == 0;
            if (!eroded[e]) continue;
            eroded_hexahedra.push_back(mesh.hexahedra[e]);
            eroded_damage.push_back(mesh.damage[e]);
            eroded_plastic_strain.push_back(mesh.plastic_strain[e]);
            eroded_id.push_back(static_cast<std::uint32_t>(e));
        }
        impl.write(g, "eroded", eroded);
        impl.write(g, "hexahedra_eroded", eroded_hexahedra);
        impl.write(g, "element_id_eroded", eroded_id);
        impl.write(g, "damage_eroded", eroded_damage);
        impl.write(g, "plastic_strain_eroded", eroded_plastic_strain);
        eroded_count = eroded_hexahedra.size();
    }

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
    snapshot.has_energy_density = densities;
    snapshot.hexahedra_eroded = eroded_count;
    snapshot.beams_alive = beams_alive.size();
}

void FieldsWriter::writeParticleForces(double time, std::span<const Eigen::Vector3d> force,
                                       std::span<const Eigen::Vector3d> torque) {
    Impl& impl = *impl_;
    impl.requireOpen();
    const auto [index, group] = impl.particlesAt(time, &SnapshotInfo::has_forces, "particle forces");
    const std::size_t n = impl.snapshots[index].particles;
    impl.requireSize("force", force.size(), n, "particle");
    impl.requireSize("torque", torque.size(), n, "particle");
    impl.write(group.get(), "force", force);
    impl.write(group.get(), "torque", torque);
    impl.snapshots[index].has_forces = true;
}

void FieldsWriter::writeContacts(double time, std::span<const std::array<std::uint32_t, 2>> pairs,
                                 std::span<const double> normal_force) {
    Impl& impl = *impl_;
    impl.requireOpen();
    const auto [index, group] = impl.particlesAt(time, &SnapshotInfo::has_contacts, "contacts");
    impl.requireSize("contact_normal_force", normal_force.size(), pairs.size(), "contact");
    impl.requireNodes("contacts", pairs, impl.snapshots[index].particles);
    impl.write(group.get(), "contacts", pairs);
    impl.write(group.get(), "contact_normal_force", normal_force);
    SnapshotInfo& snapshot = impl.snapshots[index];
    snapshot.has_contacts = true;
    snapshot.contacts = pairs.size();
}

void FieldsWriter::writeWalls(double time, std::span<const WallSurface> walls) {
    Impl& impl = *impl_;
    impl.requireOpen();
    for (std::size_t w = 0; w < walls.size(); ++w)
        impl.requireNodes("walls[" + std::to_string(w) + "].triangles", walls[w].triangles,
                          walls[w].vertices.size());
    const auto [index, snapshot_group] = impl.snapshotFor(time, &SnapshotInfo::has_walls);
    const H5Id group = impl.createGroup(snapshot_group.get(), "walls");
    std::vector<WallInfo> info;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const H5Id wall = impl.createGroup(group.get(), "wall_" + std::to_string(w));
        impl.writeName(wall.get(), walls[w].name);
        impl.write(wall.get(), "vertices", walls[w].vertices);
        impl.write(wall.get(), "triangles", walls[w].triangles);
        info.push_back({walls[w].name, walls[w].vertices.size(), walls[w].triangles.size()});
    }
    SnapshotInfo& snapshot = impl.snapshots[index];
    snapshot.has_walls = true;
    snapshot.walls = std::move(info);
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

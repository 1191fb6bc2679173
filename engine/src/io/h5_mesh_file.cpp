// mesh.h5 on the HDF5 C API (whole datasets, contiguous) and its XDMF 3 index; the reader checks
// every shape, type and value, since users point scene files at mesh files they may have made.
#include "rubble/engine/io/mesh_file.hpp"

#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/file_format.hpp"

#include "h5_handle.hpp"
#include "h5_identity.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>

namespace rubble::io {
namespace {

namespace fs = std::filesystem;

using Hex = std::array<std::uint32_t, 8>;
using Beam = std::array<std::uint32_t, 2>;

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double) && sizeof(Hex) == 8 * sizeof(std::uint32_t) &&
                  sizeof(Beam) == 2 * sizeof(std::uint32_t),
              "rows are written and read as contiguous n x N arrays");

// ---------------------------------------------------------------------------------------------
// Writing

/// std::invalid_argument naming the file.
[[noreturn]] void refuse(const fs::path& file, const std::string& what) {
    throw std::invalid_argument("mesh '" + file.string() + "': " + what);
}

void requireSize(const fs::path& file, const char* field, std::size_t size, std::size_t expected, const char* per) {
    if (size == expected) return;
    refuse(file, std::string(field) + " holds " + std::to_string(size) + " entries, expected " +
                     std::to_string(expected) + " (one per " + per + ")");
}

template <std::size_t N>
void requireNodes(const fs::path& file, const char* field, const std::vector<std::array<std::uint32_t, N>>& cells,
                  std::size_t nodes) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
        for (const std::uint32_t node : cells[c]) {
            if (node >= nodes) {
                refuse(file, std::string(field) + "[" + std::to_string(c) + "] names node " + std::to_string(node) +
                                 " of " + std::to_string(nodes));
            }
        }
    }
}

void requireCodes(const fs::path& file, const char* field, const std::vector<std::uint8_t>& codes, std::uint8_t max,
                  const char* what) {
    for (std::size_t i = 0; i < codes.size(); ++i) {
        if (codes[i] > max) {
            refuse(file, std::string(field) + "[" + std::to_string(i) + "] is " + std::to_string(codes[i]) +
                             ", above the largest " + what + " " + std::to_string(max));
        }
    }
}

void validate(const fs::path& file, const MeshData& mesh) {
    const std::size_t nodes = mesh.nodes.size(), elements = mesh.hexahedra.size(), beams = mesh.beams.size();
    if (nodes > std::numeric_limits<std::uint32_t>::max())
        refuse(file, std::to_string(nodes) + " nodes do not fit 32-bit node indices");
    for (std::size_t n = 0; n < nodes; ++n) {
        if (!mesh.nodes[n].allFinite()) refuse(file, "nodes[" + std::to_string(n) + "] is not finite");
    }
    if (!mesh.hexahedron_component.empty())
        requireSize(file, "hexahedron_component", mesh.hexahedron_component.size(), elements, "hexahedron");
    requireSize(file, "beam_diameter", mesh.beam_diameter.size(), beams, "beam");
    if (!mesh.beam_component.empty()) requireSize(file, "beam_component", mesh.beam_component.size(), beams, "beam");
    requireNodes(file, "hexahedra", mesh.hexahedra, nodes);
    requireNodes(file, "beams", mesh.beams, nodes);
    requireCodes(file, "hexahedron_component", mesh.hexahedron_component, kMaxMeshComponent, "component code");
    requireCodes(file, "beam_component", mesh.beam_component, kMaxMeshComponent, "component code");
    if (!mesh.hexahedron_level.empty())
        requireSize(file, "hexahedron_level", mesh.hexahedron_level.size(), elements, "hexahedron");
    if (!mesh.hexahedron_side.empty())
        requireSize(file, "hexahedron_side", mesh.hexahedron_side.size(), elements, "hexahedron");
    requireCodes(file, "hexahedron_side", mesh.hexahedron_side, kMaxMeshSide, "side code");
    if (!mesh.node_fixed.empty()) requireSize(file, "node_fixed", mesh.node_fixed.size(), nodes, "node");
    requireCodes(file, "node_fixed", mesh.node_fixed, 1, "flag");
    if (!mesh.beam_host.empty()) requireSize(file, "beam_host", mesh.beam_host.size(), beams, "beam");
    for (std::size_t b = 0; b < mesh.beam_host.size(); ++b)
        for (const std::uint32_t host : mesh.beam_host[b])
            if (host >= elements)
                refuse(file, "beam_host[" + std::to_string(b) + "] names hexahedron " + std::to_string(host) + " of " +
                                 std::to_string(elements));
    for (const MeshNodeSet& set : mesh.node_sets) {
        if (set.name.empty() || set.name.find('/') != std::string::npos)
            refuse(file, "node set name '" + set.name + "' is empty or holds a '/'");
        for (const std::uint32_t n : set.nodes)
            if (n >= nodes)
                refuse(file, "node set '" + set.name + "' names node " + std::to_string(n) + " of " + std::to_string(nodes));
    }
    for (std::size_t b = 0; b < beams; ++b) {
        const double d = mesh.beam_diameter[b];
        if (!(std::isfinite(d) && d > 0.0)) {
            std::ostringstream value;
            value << d;
            refuse(file,
                   "beam_diameter[" + std::to_string(b) + "] is " + value.str() + ", not a finite positive diameter");
        }
    }
}

/// Writes `rows` x `columns` (columns 0: a 1-D dataset of `rows`) values at `data`.
void writeDataset(hid_t file, const fs::path& tmp, const char* name, hid_t file_type, hid_t memory_type,
                  std::size_t rows, std::size_t columns, const void* data) {
    const std::array<hsize_t, 2> shape{rows, columns};
    H5Id space(require(H5Screate_simple(columns == 0 ? 1 : 2, shape.data(), nullptr), tmp, "dataspace"), H5Sclose);
    H5Id dataset(require(H5Dcreate2(file, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), tmp,
                         std::string("cannot create dataset '") + name + "'"),
                 H5Dclose);
    if (rows == 0) return;  // nothing to write, and an empty vector may hold a null pointer
    require(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), tmp,
            std::string("cannot write dataset '") + name + "'");
}

void writeH5(const fs::path& tmp, const MeshData& mesh) {
    H5Id file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (file.get() < 0) throw std::runtime_error("cannot create HDF5 file '" + tmp.string() + "'");
    const hid_t f = file.get();
    writeFileIdentity(f, kMeshFormat, tmp);
    writeDataset(f, tmp, "nodes", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mesh.nodes.size(), 3, mesh.nodes.data());
    writeDataset(f, tmp, "hexahedra", H5T_STD_U32LE, H5T_NATIVE_UINT32, mesh.hexahedra.size(), 8,
                 mesh.hexahedra.data());
    if (!mesh.hexahedron_component.empty()) {
        writeDataset(f, tmp, "hexahedron_component", H5T_STD_U8LE, H5T_NATIVE_UINT8, mesh.hexahedron_component.size(),
                     0, mesh.hexahedron_component.data());
    }
    if (!mesh.beams.empty()) {
        writeDataset(f, tmp, "beams", H5T_STD_U32LE, H5T_NATIVE_UINT32, mesh.beams.size(), 2, mesh.beams.data());
        writeDataset(f, tmp, "beam_diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mesh.beam_diameter.size(), 0,
                     mesh.beam_diameter.data());
        if (!mesh.beam_component.empty()) {
            writeDataset(f, tmp, "beam_component", H5T_STD_U8LE, H5T_NATIVE_UINT8, mesh.beam_component.size(), 0,
                         mesh.beam_component.data());
        }
        if (!mesh.beam_host.empty())
            writeDataset(f, tmp, "beam_host", H5T_STD_U32LE, H5T_NATIVE_UINT32, mesh.beam_host.size(), 2,
                         mesh.beam_host.data());
    }
    const auto codes = [&](const char* name, const std::vector<std::uint8_t>& values) {
        if (!values.empty())
            writeDataset(f, tmp, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, values.size(), 0, values.data());
    };
    codes("hexahedron_level", mesh.hexahedron_level);
    codes("hexahedron_side", mesh.hexahedron_side);
    codes("node_fixed", mesh.node_fixed);
    if (!mesh.node_sets.empty()) {
        H5Id group(require(H5Gcreate2(f, "node_sets", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), tmp,
                           "cannot create group 'node_sets'"),
                   H5Gclose);
        for (const MeshNodeSet& set : mesh.node_sets)
            writeDataset(group.get(), tmp, set.name.c_str(), H5T_STD_U32LE, H5T_NATIVE_UINT32, set.nodes.size(), 0,
                         set.nodes.data());
    }
    require(H5Fclose(file.release()), tmp, "cannot close the file");
}

/// Text content escaped for XML (a path may hold '&' or '<').
std::string xmlEscaped(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

/// XDMF 3: a spatial collection of the hexahedra and the beams on the one /nodes dataset.
std::string xdmfText(const fs::path& h5_path, const fs::path& xdmf_path, const MeshData& mesh) {
    const std::string h5 =
        xmlEscaped(fs::absolute(h5_path).lexically_relative(fs::absolute(xdmf_path).parent_path()).generic_string());
    std::ostringstream out;
    const auto item = [&](const char* indent, const std::string& dimensions, const char* type, int precision,
                          const char* dataset) {
        out << indent << "<DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << type << "\" Precision=\""
            << precision << "\" Format=\"HDF\">" << h5 << ":/" << dataset << "</DataItem>\n";
    };
    const auto grid = [&](const char* name, const char* topology, std::size_t cells, std::size_t nodes_per_cell,
                          const char* connectivity) {
        const std::string count = std::to_string(cells);
        out << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
            << "        <Topology TopologyType=\"" << topology << "\" NumberOfElements=\"" << count << "\"";
        if (nodes_per_cell == 2) out << " NodesPerElement=\"2\"";
        out << ">\n";
        item("          ", nodes_per_cell == 1 ? count : count + " " + std::to_string(nodes_per_cell), "UInt", 4,
             connectivity);
        out << "        </Topology>\n"
            << "        <Geometry GeometryType=\"XYZ\">\n";
        item("          ", std::to_string(mesh.nodes.size()) + " 3", "Float", 8, "nodes");
        out << "        </Geometry>\n";
    };
    const auto attribute = [&](const char* center, const char* name, std::size_t count, const char* type,
                               int precision, const char* dataset) {
        out << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"" << center << "\">\n";
        item("          ", std::to_string(count), type, precision, dataset);
        out << "        </Attribute>\n";
    };
    const auto cellAttribute = [&](const char* name, std::size_t cells, const char* type, int precision,
                                   const char* dataset) { attribute("Cell", name, cells, type, precision, dataset); };
    out << "<?xml version=\"1.0\" ?>\n"
        << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
        << "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    if (!mesh.hexahedra.empty()) {
        const std::size_t m = mesh.hexahedra.size();
        grid("hexahedra", "Hexahedron", m, 8, "hexahedra");
        if (!mesh.hexahedron_component.empty()) cellAttribute("component", m, "UChar", 1, "hexahedron_component");
        if (!mesh.hexahedron_level.empty()) cellAttribute("level", m, "UChar", 1, "hexahedron_level");
        if (!mesh.hexahedron_side.empty()) cellAttribute("side", m, "UChar", 1, "hexahedron_side");
        if (!mesh.node_fixed.empty()) attribute("Node", "fixed", mesh.nodes.size(), "UChar", 1, "node_fixed");
        out << "      </Grid>\n";
    }
    if (!mesh.beams.empty()) {
        const std::size_t k = mesh.beams.size();
        grid("beams", "Polyline", k, 2, "beams");
        cellAttribute("diameter", k, "Float", 8, "beam_diameter");
        if (!mesh.beam_component.empty()) cellAttribute("component", k, "UChar", 1, "beam_component");
        out << "      </Grid>\n";
    }
    for (const MeshNodeSet& set : mesh.node_sets) {
        if (set.nodes.empty()) continue;
        const std::string name = "set " + xmlEscaped(set.name), dataset = "node_sets/" + xmlEscaped(set.name);
        grid(name.c_str(), "Polyvertex", set.nodes.size(), 1, dataset.c_str());
        out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    return out.str();
}

// ---------------------------------------------------------------------------------------------
// Reading

/// One dataset, opened and checked for rank and columns.
struct Dataset {
    H5Id id;
    H5Id type;
    std::size_t rows;
    std::size_t columns;  // 0 for a 1-D dataset
    H5T_class_t type_class;
};

/// runtime_error "mesh file 'PATH': WHAT".
[[noreturn]] void failFile(const fs::path& path, const std::string& what) {
    throw std::runtime_error("mesh file '" + path.string() + "': " + what);
}

/// The file opened read-only, once it is known to exist and to be HDF5.
hid_t openMeshFile(const fs::path& path) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (!fs::exists(status)) failFile(path, "does not exist");
    if (fs::is_directory(status)) failFile(path, "is a directory, not an HDF5 mesh file");
    if (H5Fis_hdf5(path.c_str()) <= 0) failFile(path, "is not an HDF5 file");
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) failFile(path, "cannot be opened as an HDF5 file");
    return file;
}

class MeshReader {
public:
    explicit MeshReader(const fs::path& path) : path_(path), file_(openMeshFile(path), H5Fclose) {}

    [[noreturn]] void fail(const std::string& what) const { failFile(path_, what); }
    [[noreturn]] void fail(const char* dataset, const std::string& what) const {
        fail(std::string("dataset '/") + dataset + "' " + what);
    }

    void checkFormat() const {
        const auto attribute = [&](const char* name) { return readStringAttribute(file_.get(), name, path_); };
        requireFormat(path_, attribute("format"), kMeshFormat, attribute("rubble_version"), attribute("rubble_commit"));
    }

    bool has(const char* name) const { return H5Lexists(file_.get(), name, H5P_DEFAULT) > 0; }

    /// Opens a dataset of `columns` columns (0: 1-D) and of the type class wanted.
    Dataset open(const char* name, std::size_t columns, H5T_class_t wanted) const {
        if (!has(name)) fail(name, "is missing");
        H5Id id(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
        if (id.get() < 0) fail(name, "cannot be opened (is it a dataset?)");
        H5Id space(H5Dget_space(id.get()), H5Sclose);
        if (space.get() < 0) fail(name, "has no readable dataspace");
        const int rank = H5Sget_simple_extent_ndims(space.get());
        std::array<hsize_t, 2> dims{0, 0};
        if (rank == 1 || rank == 2) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
        const int wanted_rank = columns == 0 ? 1 : 2;
        if (rank != wanted_rank || (columns != 0 && dims[1] != columns)) {
            std::string shape = rank <= 0 ? std::string("scalar or empty") : std::string();
            if (rank == 1 || rank == 2)
                shape = std::to_string(dims[0]) + (rank == 2 ? " x " + std::to_string(dims[1]) : "");
            if (rank > 2) shape = "rank " + std::to_string(rank);
            fail(name, "has shape " + shape + ", expected " +
                           (columns == 0 ? std::string("a 1-D array") : "n x " + std::to_string(columns)));
        }
        H5Id type(H5Dget_type(id.get()), H5Tclose);
        if (type.get() < 0) fail(name, "has no readable type");
        const H5T_class_t type_class = H5Tget_class(type.get());
        if (type_class != wanted) {
            fail(name, std::string("holds ") + className(type_class) + " values, expected " + className(wanted));
        }
        return {std::move(id), std::move(type), static_cast<std::size_t>(dims[0]), columns, type_class};
    }

    /// Floating-point values (any precision) as double, each finite.
    void readReal(const char* name, const Dataset& d, double* out) const {
        const std::size_t count = d.rows * std::max<std::size_t>(d.columns, 1);
        if (count == 0) return;
        if (H5Dread(d.id.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
            fail(name, "cannot be read");
        for (std::size_t i = 0; i < count; ++i) {
            if (!std::isfinite(out[i])) {
                std::ostringstream value;
                value << out[i];
                fail(name, "row " + std::to_string(i / std::max<std::size_t>(d.columns, 1)) +
                               " holds a non-finite value (" + value.str() + ")");
            }
        }
    }

    /// Integer values (any width and sign) as T, each in [0, max_value]; `bound` ends the message
    /// for a value out of range.
    template <class T>
    void readUnsigned(const char* name, const Dataset& d, T* out, std::uint64_t max_value,
                      const std::string& bound) const {
        const std::size_t columns = std::max<std::size_t>(d.columns, 1), count = d.rows * columns;
        if (count == 0) return;
        const bool is_signed = H5Tget_sign(d.type.get()) == H5T_SGN_2;
        const auto outOfRange = [&](std::size_t i, const std::string& value) {
            fail(name, "row " + std::to_string(i / columns) + " holds " + value + ", " + bound);
        };
        if (!is_signed && H5Tget_size(d.type.get()) <= sizeof(T)) {  // the written type: read in place
            if (H5Dread(d.id.get(), nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
                fail(name, "cannot be read");
            for (std::size_t i = 0; i < count; ++i) {
                if (out[i] > max_value) outOfRange(i, std::to_string(out[i]));
            }
            return;
        }
        if (is_signed) {
            std::vector<std::int64_t> values(count);
            if (H5Dread(d.id.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
                fail(name, "cannot be read");
            for (std::size_t i = 0; i < count; ++i) {
                if (values[i] < 0 || static_cast<std::uint64_t>(values[i]) > max_value)
                    outOfRange(i, std::to_string(values[i]));
                out[i] = static_cast<T>(values[i]);
            }
        } else {
            std::vector<std::uint64_t> values(count);
            if (H5Dread(d.id.get(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
                fail(name, "cannot be read");
            for (std::size_t i = 0; i < count; ++i) {
                if (values[i] > max_value) outOfRange(i, std::to_string(values[i]));
                out[i] = static_cast<T>(values[i]);
            }
        }
    }

    /// Node pairs or hexahedra: `columns` indices per row, each naming one of `nodes` nodes.
    template <std::size_t N>
    std::vector<std::array<std::uint32_t, N>> readCells(const char* name, std::size_t nodes) const {
        const Dataset d = open(name, N, H5T_INTEGER);
        std::vector<std::array<std::uint32_t, N>> cells(d.rows);
        if (nodes == 0 && d.rows > 0) fail(name, "has " + std::to_string(d.rows) + " rows but '/nodes' is empty");
        readUnsigned(name, d, cells.empty() ? nullptr : cells.front().data(), nodes == 0 ? 0 : nodes - 1,
                     "a node index out of range ('/nodes' holds " + std::to_string(nodes) + " nodes)");
        return cells;
    }

    /// An optional dataset of one code per row of `of`: empty when absent, each code at most `max`.
    std::vector<std::uint8_t> readCodes(const char* name, std::size_t rows, const char* of, std::uint8_t max,
                                        const char* what) const {
        std::vector<std::uint8_t> codes;
        if (!has(name)) return codes;
        const Dataset d = open(name, 0, H5T_INTEGER);
        requireRows(name, d, rows, of);
        codes.resize(d.rows);
        readUnsigned(name, d, codes.data(), max, std::string("above the largest ") + what + " " + std::to_string(max));
        return codes;
    }

    std::vector<std::uint8_t> readComponents(const char* name, std::size_t cells, const char* of) const {
        return readCodes(name, cells, of, kMaxMeshComponent, "component code");
    }

    /// Names of the links in a group (empty when the group is absent).
    std::vector<std::string> groupMembers(const char* group) const {
        std::vector<std::string> names;
        if (!has(group)) return names;
        H5Id g(H5Gopen2(file_.get(), group, H5P_DEFAULT), H5Gclose);
        if (g.get() < 0) fail(std::string("'/") + group + "' is not a group");
        H5G_info_t info;
        if (H5Gget_info(g.get(), &info) < 0) fail(std::string("group '/") + group + "' cannot be read");
        for (hsize_t i = 0; i < info.nlinks; ++i) {
            const ssize_t size = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
            if (size < 0) fail(std::string("group '/") + group + "' cannot be listed");
            std::string name(static_cast<std::size_t>(size), '\0');
            H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
            names.push_back(std::move(name));
        }
        return names;
    }

    void requireRows(const char* name, const Dataset& d, std::size_t rows, const char* of) const {
        if (d.rows == rows) return;
        fail(name, "holds " + std::to_string(d.rows) + " entries, expected " + std::to_string(rows) +
                       " (one per row of '/" + of + "')");
    }

private:
    template <class T>
    static hid_t nativeType() {
        if constexpr (std::is_same_v<T, std::uint32_t>) {
            return H5T_NATIVE_UINT32;
        } else {
            static_assert(std::is_same_v<T, std::uint8_t>);
            return H5T_NATIVE_UINT8;
        }
    }

    static const char* className(H5T_class_t type_class) {
        switch (type_class) {
            case H5T_INTEGER:
                return "integer";
            case H5T_FLOAT:
                return "floating-point";
            case H5T_STRING:
                return "string";
            case H5T_COMPOUND:
                return "compound";
            case H5T_ENUM:
                return "enum";
            case H5T_ARRAY:
                return "array";
            default:
                return "non-numeric";
        }
    }

    fs::path path_;
    H5Id file_;
};

}  // namespace

void writeMeshFile(const fs::path& h5_path, const MeshData& mesh, const fs::path& xdmf_path) {
    validate(h5_path, mesh);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const fs::path tmp = temporaryPath(h5_path);
    try {
        writeH5(tmp, mesh);
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);  // no half file left behind, under either name
        throw;
    }
    commitTemporary(h5_path);
    if (!xdmf_path.empty()) writeFileAtomically(xdmf_path, xdmfText(h5_path, xdmf_path, mesh));
}

MeshData readMeshFile(const fs::path& h5_path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const MeshReader reader(h5_path);
    reader.checkFormat();
    MeshData mesh;

    const Dataset nodes = reader.open("nodes", 3, H5T_FLOAT);
    if (nodes.rows > std::numeric_limits<std::uint32_t>::max())
        reader.fail("nodes", "holds " + std::to_string(nodes.rows) + " nodes, more than 32-bit indices can name");
    mesh.nodes.resize(nodes.rows);
    reader.readReal("nodes", nodes, mesh.nodes.empty() ? nullptr : mesh.nodes.front().data());

    mesh.hexahedra = reader.readCells<8>("hexahedra", mesh.nodes.size());
    mesh.hexahedron_component = reader.readComponents("hexahedron_component", mesh.hexahedra.size(), "hexahedra");

    if (reader.has("beams")) mesh.beams = reader.readCells<2>("beams", mesh.nodes.size());
    if (!mesh.beams.empty() || reader.has("beam_diameter")) {
        if (!reader.has("beam_diameter"))
            reader.fail("beam_diameter",
                        "is missing (required with the " + std::to_string(mesh.beams.size()) + " beams)");
        const Dataset diameter = reader.open("beam_diameter", 0, H5T_FLOAT);
        reader.requireRows("beam_diameter", diameter, mesh.beams.size(), "beams");
        mesh.beam_diameter.resize(diameter.rows);
        reader.readReal("beam_diameter", diameter, mesh.beam_diameter.data());
        for (std::size_t b = 0; b < mesh.beam_diameter.size(); ++b) {
            if (!(mesh.beam_diameter[b] > 0.0)) {
                std::ostringstream value;
                value << mesh.beam_diameter[b];
                reader.fail("beam_diameter",
                            "row " + std::to_string(b) + " holds " + value.str() + ", not a positive diameter");
            }
        }
    }
    mesh.beam_component = reader.readComponents("beam_component", mesh.beams.size(), "beams");
    if (reader.has("beam_host")) {
        const Dataset hosts = reader.open("beam_host", 2, H5T_INTEGER);
        reader.requireRows("beam_host", hosts, mesh.beams.size(), "beams");
        mesh.beam_host.resize(hosts.rows);
        if (mesh.hexahedra.empty() && hosts.rows > 0) reader.fail("beam_host", "names hosts but '/hexahedra' is empty");
        reader.readUnsigned("beam_host", hosts, mesh.beam_host.empty() ? nullptr : mesh.beam_host.front().data(),
                            mesh.hexahedra.empty() ? 0 : mesh.hexahedra.size() - 1,
                            "a hexahedron index out of range ('/hexahedra' holds " +
                                std::to_string(mesh.hexahedra.size()) + ")");
    }
    mesh.hexahedron_level = reader.readCodes("hexahedron_level", mesh.hexahedra.size(), "hexahedra", 255, "level");
    mesh.hexahedron_side = reader.readCodes("hexahedron_side", mesh.hexahedra.size(), "hexahedra", kMaxMeshSide,
                                            "side code");
    mesh.node_fixed = reader.readCodes("node_fixed", mesh.nodes.size(), "nodes", 1, "flag");
    for (const std::string& name : reader.groupMembers("node_sets")) {
        const std::string path = "node_sets/" + name;
        const Dataset d = reader.open(path.c_str(), 0, H5T_INTEGER);
        MeshNodeSet set{name, std::vector<std::uint32_t>(d.rows)};
        reader.readUnsigned(path.c_str(), d, set.nodes.data(), mesh.nodes.empty() ? 0 : mesh.nodes.size() - 1,
                            "a node index out of range ('/nodes' holds " + std::to_string(mesh.nodes.size()) + " nodes)");
        mesh.node_sets.push_back(std::move(set));
    }
    return mesh;
}

}  // namespace rubble::io

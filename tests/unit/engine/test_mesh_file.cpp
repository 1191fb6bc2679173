// mesh.h5 + mesh.xdmf: exact round trip, the XDMF index, and the reader's refusals (each message
// names the file and the dataset), with broken files made through the HDF5 C API.
#include "rubble/engine/build_info.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/mesh_file.hpp"

#include "hdf5_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>  // Debian's serial HDF5, when the test target lacks HDF5's include path
#endif

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using rubble::io::MeshData;
using rubble::io::readMeshFile;
using rubble::io::writeMeshFile;
using rubble::test::freshFolder;
using rubble::test::readText;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;

/// Two unit cubes side by side along x (12 nodes, 2 hexahedra) and three rebar segments.
MeshData twoHexMesh() {
    MeshData mesh;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) mesh.nodes.emplace_back(0.5 * i + 0.125, 0.25 * j - 1.0 / 3.0, 0.3 * k);
    const auto n = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 3 * j + 6 * k; };
    for (std::uint32_t i = 0; i < 2; ++i) {
        mesh.hexahedra.push_back({n(i, 0, 0), n(i + 1, 0, 0), n(i + 1, 1, 0), n(i, 1, 0), n(i, 0, 1), n(i + 1, 0, 1),
                                  n(i + 1, 1, 1), n(i, 1, 1)});
    }
    mesh.hexahedron_component = {1, 5};
    mesh.beams = {{0, 1}, {1, 2}, {6, 7}};
    mesh.beam_diameter = {0.012, 0.016, 0.0095};
    mesh.beam_component = {1, 1, 2};
    return mesh;
}

void expectEqual(const MeshData& a, const MeshData& b) {
    EXPECT_EQ(a.nodes, b.nodes);  // bitwise: doubles written and read as float64
    EXPECT_EQ(a.hexahedra, b.hexahedra);
    EXPECT_EQ(a.hexahedron_component, b.hexahedron_component);
    EXPECT_EQ(a.beams, b.beams);
    EXPECT_EQ(a.beam_diameter, b.beam_diameter);
    EXPECT_EQ(a.beam_component, b.beam_component);
    EXPECT_EQ(a.hexahedron_level, b.hexahedron_level);
    EXPECT_EQ(a.hexahedron_side, b.hexahedron_side);
    EXPECT_EQ(a.node_fixed, b.node_fixed);
    EXPECT_EQ(a.beam_host, b.beam_host);
    ASSERT_EQ(a.node_sets.size(), b.node_sets.size());
    for (std::size_t s = 0; s < a.node_sets.size(); ++s) {
        EXPECT_EQ(a.node_sets[s].name, b.node_sets[s].name);
        EXPECT_EQ(a.node_sets[s].nodes, b.node_sets[s].nodes);
    }
}

/// The runtime_error message of readMeshFile(path); fails the test when it does not throw.
std::string readError(const fs::path& path) {
    try {
        readMeshFile(path);
    } catch (const std::runtime_error& error) {
        return error.what();
    }
    ADD_FAILURE() << "readMeshFile('" << path << "') did not throw";
    return {};
}

/// The invalid_argument message of writeMeshFile(path, mesh); fails the test when it does not throw.
std::string writeError(const fs::path& path, const MeshData& mesh) {
    try {
        writeMeshFile(path, mesh);
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    ADD_FAILURE() << "writeMeshFile('" << path << "') did not throw";
    return {};
}

std::size_t countOf(const std::string& text, const std::string& needle) {
    std::size_t count = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size()))
        ++count;
    return count;
}

// --- making files through the HDF5 C API -------------------------------------------------------

void writeFormatAttribute(hid_t file, const char* format) { EXPECT_TRUE(rubble::test::writeStringAttribute(file, "format", format)); }


/// Writes `values` as a rows x columns dataset (columns 0: 1-D) of the given file type.
template <class T>
void writeDataset(hid_t file, const char* name, hid_t file_type, hid_t memory_type, std::size_t rows,
                  std::size_t columns, const std::vector<T>& values) {
    const std::array<hsize_t, 2> shape{rows, columns};
    const hid_t space = H5Screate_simple(columns == 0 ? 1 : 2, shape.data(), nullptr);
    const hid_t dataset = H5Dcreate2(file, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(dataset, 0) << name;
    if (!values.empty()) {
        EXPECT_GE(H5Dwrite(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    }
    H5Dclose(dataset);
    H5Sclose(space);
}

/// Opens a written mesh file for editing, replaces (or, with no values, deletes) one dataset.
template <class T>
void replaceDataset(const fs::path& path, const char* name, hid_t file_type, hid_t memory_type, std::size_t rows,
                    std::size_t columns, const std::vector<T>& values, bool remove_only = false) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    if (H5Lexists(file, name, H5P_DEFAULT) > 0) {
        EXPECT_GE(H5Ldelete(file, name, H5P_DEFAULT), 0);
    }
    if (!remove_only) writeDataset(file, name, file_type, memory_type, rows, columns, values);
    H5Fclose(file);
}

void removeDataset(const fs::path& path, const char* name) {
    replaceDataset(path, name, H5T_NATIVE_UINT8, H5T_NATIVE_UINT8, 0, 0, std::vector<std::uint8_t>{}, true);
}

/// Flattens the hexahedra of a mesh into one row-major vector.
template <class T>
std::vector<T> flatHexahedra(const MeshData& mesh) {
    std::vector<T> flat;
    for (const auto& hex : mesh.hexahedra)
        for (const std::uint32_t node : hex) flat.push_back(static_cast<T>(node));
    return flat;
}

std::vector<double> flatNodes(const MeshData& mesh) {
    std::vector<double> flat;
    for (const auto& node : mesh.nodes) flat.insert(flat.end(), {node.x(), node.y(), node.z()});
    return flat;
}

}  // namespace

TEST(MeshFile, RoundTripIsExactWithComponentsAndBeams) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const MeshData mesh = twoHexMesh();
    writeMeshFile(folder / "mesh.h5", mesh, folder / "mesh.xdmf");
    EXPECT_TRUE(fs::exists(folder / "mesh.h5"));
    EXPECT_TRUE(fs::exists(folder / "mesh.xdmf"));
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(folder / "mesh.h5")));
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(folder / "mesh.xdmf")));
    expectEqual(readMeshFile(folder / "mesh.h5"), mesh);

    // The stored layout is the documented one: shapes, file types and the format attribute.
    const hid_t file = H5Fopen((folder / "mesh.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto expectDataset = [&](const char* name, std::vector<hsize_t> shape, hid_t type) {
        const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
        ASSERT_GE(dataset, 0) << name;
        const hid_t space = H5Dget_space(dataset);
        std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
        H5Sget_simple_extent_dims(space, dims.data(), nullptr);
        EXPECT_EQ(dims, shape) << name;
        const hid_t stored = H5Dget_type(dataset);
        EXPECT_GT(H5Tequal(stored, type), 0) << name;
        H5Tclose(stored);
        H5Sclose(space);
        H5Dclose(dataset);
    };
    expectDataset("/nodes", {12, 3}, H5T_IEEE_F64LE);
    expectDataset("/hexahedra", {2, 8}, H5T_STD_U32LE);
    expectDataset("/hexahedron_component", {2}, H5T_STD_U8LE);
    expectDataset("/beams", {3, 2}, H5T_STD_U32LE);
    expectDataset("/beam_diameter", {3}, H5T_IEEE_F64LE);
    expectDataset("/beam_component", {3}, H5T_STD_U8LE);
    EXPECT_EQ(rubble::test::stringAttribute(file, "format"), "rubble-mesh-1");
    EXPECT_EQ(rubble::test::stringAttribute(file, "rubble_version"), rubble::buildInfo().version);
    EXPECT_EQ(rubble::test::stringAttribute(file, "rubble_commit"), rubble::buildInfo().commit);
    H5Fclose(file);
}

/// twoHexMesh with the building datasets `rubble mesh` adds.
static MeshData buildingMesh() {
    MeshData mesh = twoHexMesh();
    mesh.hexahedron_level = {0, 2};
    mesh.hexahedron_side = {1, 4};
    mesh.node_fixed.assign(mesh.nodes.size(), 0);
    mesh.node_fixed[0] = mesh.node_fixed[3] = 1;
    mesh.beam_host = {{0, 0}, {0, 1}, {1, 1}};
    mesh.node_sets = {{"column_foot", {0, 3, 6}}, {"line_A", {2, 5}}, {"wall_foot", {}}};  // names sort as HDF5 lists them
    return mesh;
}

TEST(MeshFile, BuildingDatasetsRoundTripAndShowInTheXdmf) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const MeshData mesh = buildingMesh();
    writeMeshFile(folder / "mesh.h5", mesh, folder / "mesh.xdmf");
    expectEqual(readMeshFile(folder / "mesh.h5"), mesh);
    const std::string xdmf = readText(folder / "mesh.xdmf");
    for (const char* needle : {"Name=\"level\"", "Name=\"side\"", "Name=\"fixed\" AttributeType=\"Scalar\" Center=\"Node\"",
                               "Name=\"set line_A\"", "mesh.h5:/node_sets/column_foot"})
        EXPECT_NE(xdmf.find(needle), std::string::npos) << needle;
    EXPECT_EQ(xdmf.find("set wall_foot"), std::string::npos);  // an empty set has no grid

    const fs::path path = folder / "bad.h5";
    const auto refused = [&](const MeshData& bad, const std::string& expected) {
        const std::string message = writeError(path, bad);
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    };
    MeshData bad = buildingMesh();
    bad.hexahedron_side[1] = 5;
    refused(bad, "hexahedron_side[1] is 5");
    bad = buildingMesh();
    bad.beam_host[2][1] = 2;
    refused(bad, "beam_host[2] names hexahedron 2 of 2");
    bad = buildingMesh();
    bad.node_fixed.pop_back();
    refused(bad, "node_fixed holds 11 entries, expected 12");
    bad = buildingMesh();
    bad.node_sets[1].nodes.push_back(99);
    refused(bad, "node set 'line_A' names node 99 of 12");
    bad = buildingMesh();
    bad.node_sets[0].name = "a/b";
    refused(bad, "node set name 'a/b'");
}

TEST(MeshFile, MeshWithoutBeamsOrComponentsOmitsThemAndReadsBackEmpty) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    MeshData mesh = twoHexMesh();
    mesh.beams.clear();
    mesh.beam_diameter.clear();
    mesh.beam_component.clear();
    writeMeshFile(folder / "mesh.h5", mesh, folder / "mesh.xdmf");
    MeshData back = readMeshFile(folder / "mesh.h5");
    expectEqual(back, mesh);
    EXPECT_TRUE(back.beams.empty() && back.beam_diameter.empty() && back.beam_component.empty());

    const hid_t file = H5Fopen((folder / "mesh.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(H5Lexists(file, "beams", H5P_DEFAULT), 0);
    EXPECT_EQ(H5Lexists(file, "beam_diameter", H5P_DEFAULT), 0);
    EXPECT_EQ(H5Lexists(file, "beam_component", H5P_DEFAULT), 0);
    H5Fclose(file);
    const std::string xdmf = readText(folder / "mesh.xdmf");
    EXPECT_NE(xdmf.find("TopologyType=\"Hexahedron\" NumberOfElements=\"2\""), std::string::npos);
    EXPECT_EQ(xdmf.find("Polyline"), std::string::npos);

    // No components either: the dataset is left out, the reader gives an empty vector.
    mesh.hexahedron_component.clear();
    writeMeshFile(folder / "bare.h5", mesh);
    back = readMeshFile(folder / "bare.h5");
    expectEqual(back, mesh);
    EXPECT_FALSE(fs::exists(folder / "bare.xdmf"));

    // And an empty mesh is a valid (if useless) file.
    writeMeshFile(folder / "empty.h5", MeshData{}, folder / "empty.xdmf");
    expectEqual(readMeshFile(folder / "empty.h5"), MeshData{});
}

TEST(MeshFile, XdmfShowsHexahedraWithComponentsAndBeamsAsPolylinesOverOneGeometry) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    writeMeshFile(folder / "mesh.h5", twoHexMesh(), folder / "mesh.xdmf");
    const std::string xdmf = readText(folder / "mesh.xdmf");
    EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\">"), std::string::npos);
    EXPECT_NE(xdmf.find("TopologyType=\"Hexahedron\" NumberOfElements=\"2\""), std::string::npos) << xdmf;
    EXPECT_NE(xdmf.find("TopologyType=\"Polyline\" NumberOfElements=\"3\" NodesPerElement=\"2\""), std::string::npos)
        << xdmf;
    EXPECT_NE(xdmf.find("Dimensions=\"2 8\""), std::string::npos);
    EXPECT_NE(xdmf.find("Dimensions=\"3 2\""), std::string::npos);
    // Both grids on the same node dataset, by a path relative to the .xdmf.
    EXPECT_EQ(countOf(xdmf, ">mesh.h5:/nodes</DataItem>"), 2u) << xdmf;
    EXPECT_NE(xdmf.find("Dimensions=\"12 3\""), std::string::npos);
    EXPECT_NE(xdmf.find("<Attribute Name=\"component\" AttributeType=\"Scalar\" Center=\"Cell\">"), std::string::npos);
    EXPECT_NE(xdmf.find(">mesh.h5:/hexahedron_component</DataItem>"), std::string::npos);
    EXPECT_NE(xdmf.find(">mesh.h5:/beam_diameter</DataItem>"), std::string::npos);
    EXPECT_NE(xdmf.find(">mesh.h5:/beam_component</DataItem>"), std::string::npos);
    EXPECT_EQ(countOf(xdmf, "<Grid "), 3u);  // the collection, hexahedra, beams
    EXPECT_EQ(countOf(xdmf, "<Grid "), countOf(xdmf, "</Grid>"));

    // An .xdmf in another folder points at the .h5 relative to itself.
    fs::create_directories(folder / "view");
    writeMeshFile(folder / "mesh.h5", twoHexMesh(), folder / "view" / "mesh.xdmf");
    EXPECT_EQ(countOf(readText(folder / "view" / "mesh.xdmf"), ">../mesh.h5:/nodes</DataItem>"), 2u);
}

TEST(MeshFile, ReadingRefusesAMissingFileAndATextFile) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const fs::path missing = folder / "nowhere.h5";
    std::string message = readError(missing);
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;

    const fs::path text = writeFile(folder / "mesh.h5", "[mesh]\nnodes = 12\n");
    message = readError(text);
    EXPECT_NE(message.find(text.string()), std::string::npos) << message;
    EXPECT_NE(message.find("not an HDF5 file"), std::string::npos) << message;
}

TEST(MeshFile, ReadingRefusesAFileLackingHexahedraOrTheFormat) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const MeshData mesh = twoHexMesh();
    const fs::path path = folder / "handmade.h5";
    {
        const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        writeFormatAttribute(file, "rubble-mesh-1");
        writeDataset(file, "nodes", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mesh.nodes.size(), 3, flatNodes(mesh));
        H5Fclose(file);
    }
    std::string message = readError(path);
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("'/hexahedra' is missing"), std::string::npos) << message;

    // The same file with the connectivity added (as h5py writes integers: int64) reads.
    {
        const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        writeDataset(file, "hexahedra", H5T_STD_I64LE, H5T_NATIVE_INT64, 2, 8, flatHexahedra<std::int64_t>(mesh));
        H5Fclose(file);
    }
    const MeshData back = readMeshFile(path);
    EXPECT_EQ(back.nodes, mesh.nodes);
    EXPECT_EQ(back.hexahedra, mesh.hexahedra);
    EXPECT_TRUE(back.hexahedron_component.empty() && back.beams.empty());

    // Without /nodes.
    removeDataset(path, "nodes");
    message = readError(path);
    EXPECT_NE(message.find("'/nodes' is missing"), std::string::npos) << message;

    // Another format, and none.
    const fs::path other = folder / "other.h5";
    {
        const hid_t file = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        writeFormatAttribute(file, "rubble-mesh-0");
        H5Fclose(file);
    }
    message = readError(other);
    EXPECT_NE(message.find(other.string()), std::string::npos) << message;
    EXPECT_NE(message.find("format \"rubble-mesh-0\" is not one this build (rubble " + rubble::buildInfo().version +
                           ") reads \"rubble-mesh-1\""),
              std::string::npos)
        << message;
    // A newer version of the format, from a newer build: the message names that build.
    {
        const hid_t file = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        writeFormatAttribute(file, "rubble-mesh-2");
        EXPECT_TRUE(rubble::test::writeStringAttribute(file, "rubble_version", "9.9.9"));
        EXPECT_TRUE(rubble::test::writeStringAttribute(file, "rubble_commit", "0123456789ab"));
        H5Fclose(file);
    }
    message = readError(other);
    EXPECT_NE(message.find("format \"rubble-mesh-2\" is not one"), std::string::npos) << message;
    EXPECT_NE(message.find("written by rubble 9.9.9 (commit 0123456789ab)"), std::string::npos) << message;
    {
        const hid_t file = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        H5Fclose(file);
    }
    message = readError(other);
    EXPECT_NE(message.find("names no format (expected \"rubble-mesh-1\")"), std::string::npos) << message;
}

TEST(MeshFile, ReadingRefusesAnOutOfRangeNodeIndex) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const fs::path path = folder / "mesh.h5";
    const MeshData mesh = twoHexMesh();
    writeMeshFile(path, mesh);
    std::vector<std::uint32_t> hexahedra = flatHexahedra<std::uint32_t>(mesh);
    hexahedra[13] = 12;  // hexahedron 1 names node 12 of 12
    replaceDataset(path, "hexahedra", H5T_STD_U32LE, H5T_NATIVE_UINT32, 2, 8, hexahedra);
    std::string message = readError(path);
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("'/hexahedra' row 1 holds 12, a node index out of range"), std::string::npos) << message;

    // A negative index stored as a signed integer, in the beams.
    writeMeshFile(path, mesh);
    replaceDataset(path, "beams", H5T_STD_I32LE, H5T_NATIVE_INT32, 3, 2, std::vector<std::int32_t>{0, 1, 1, 2, -1, 7});
    message = readError(path);
    EXPECT_NE(message.find("'/beams' row 2 holds -1"), std::string::npos) << message;
}

TEST(MeshFile, ReadingRefusesNonFiniteCoordinatesWrongShapesTypesAndSizes) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const fs::path path = folder / "mesh.h5";
    const MeshData mesh = twoHexMesh();

    writeMeshFile(path, mesh);
    std::vector<double> nodes = flatNodes(mesh);
    nodes[3 * 4 + 1] = std::numeric_limits<double>::quiet_NaN();
    replaceDataset(path, "nodes", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 12, 3, nodes);
    std::string message = readError(path);
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("'/nodes' row 4 holds a non-finite value"), std::string::npos) << message;

    writeMeshFile(path, mesh);
    replaceDataset(path, "nodes", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 18, 2, flatNodes(mesh));
    message = readError(path);
    EXPECT_NE(message.find("'/nodes' has shape 18 x 2, expected n x 3"), std::string::npos) << message;

    writeMeshFile(path, mesh);
    replaceDataset(path, "hexahedra", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 2, 8, flatHexahedra<double>(mesh));
    message = readError(path);
    EXPECT_NE(message.find("'/hexahedra' holds floating-point values, expected integer"), std::string::npos) << message;

    writeMeshFile(path, mesh);
    replaceDataset(path, "hexahedron_component", H5T_STD_U8LE, H5T_NATIVE_UINT8, 3, 0,
                   std::vector<std::uint8_t>{1, 1, 1});
    message = readError(path);
    EXPECT_NE(message.find("'/hexahedron_component' holds 3 entries, expected 2"), std::string::npos) << message;

    writeMeshFile(path, mesh);
    replaceDataset(path, "beam_component", H5T_STD_U8LE, H5T_NATIVE_UINT8, 3, 0, std::vector<std::uint8_t>{1, 9, 1});
    message = readError(path);
    EXPECT_NE(message.find("'/beam_component' row 1 holds 9"), std::string::npos) << message;

    writeMeshFile(path, mesh);
    removeDataset(path, "beam_diameter");
    message = readError(path);
    EXPECT_NE(message.find("'/beam_diameter' is missing"), std::string::npos) << message;
}

TEST(MeshFile, WritingRefusesInconsistentData) {
    const fs::path folder = freshFolder("rubble_test_mesh");
    const fs::path path = folder / "mesh.h5";
    const auto refused = [&](const MeshData& mesh, const std::string& expected) {
        const std::string message = writeError(path, mesh);
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_FALSE(fs::exists(path));
        EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(path)));
    };
    MeshData mesh = twoHexMesh();
    mesh.hexahedra[1][6] = 12;
    refused(mesh, "hexahedra[1] names node 12 of 12");

    mesh = twoHexMesh();
    mesh.beams[2][0] = 40;
    refused(mesh, "beams[2] names node 40 of 12");

    mesh = twoHexMesh();
    mesh.nodes[3].z() = std::numeric_limits<double>::quiet_NaN();
    refused(mesh, "nodes[3] is not finite");

    mesh = twoHexMesh();
    mesh.hexahedron_component.push_back(2);
    refused(mesh, "hexahedron_component holds 3 entries, expected 2");

    mesh = twoHexMesh();
    mesh.beam_diameter.pop_back();
    refused(mesh, "beam_diameter holds 2 entries, expected 3");

    mesh = twoHexMesh();
    mesh.beam_diameter.clear();
    refused(mesh, "beam_diameter holds 0 entries, expected 3");

    mesh = twoHexMesh();
    mesh.beam_component = {1};
    refused(mesh, "beam_component holds 1 entries, expected 3");

    mesh = twoHexMesh();
    mesh.beam_diameter[0] = -0.01;
    refused(mesh, "beam_diameter[0] is -0.01");

    mesh = twoHexMesh();
    mesh.hexahedron_component[0] = 6;
    refused(mesh, "hexahedron_component[0] is 6");
}

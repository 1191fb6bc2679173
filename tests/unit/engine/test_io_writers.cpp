// Output writers: timeseries.h5 and fields.h5/.xdmf (particles with their forces and contacts, walls,
// hexahedral mesh, eroded elements) read back with the HDF5 C API; atomic replacement.
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/fields_writer.hpp"
#include "rubble/engine/io/timeseries_writer.hpp"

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
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using rubble::test::freshFolder;
using rubble::test::readText;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;

std::size_t countOf(const std::string& text, const std::string& needle) {
    std::size_t count = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos;
         at = text.find(needle, at + needle.size()))
        ++count;
    return count;
}

/// Reads a whole dataset of `file` as `memory_type`; returns its dimensions.
template <class T>
std::vector<hsize_t> readDataset(hid_t file, const std::string& name, hid_t memory_type,
                                 std::vector<T>& values) {
    const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    EXPECT_GE(dataset, 0) << name;
    const hid_t space = H5Dget_space(dataset);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    EXPECT_GE(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
    H5Sclose(space);
    H5Dclose(dataset);
    return dims;
}

double seriesValue(int series, int row) { return series * 1.0e4 + row * 0.25 - 1.0 / (row + 1); }

}  // namespace

TEST(TimeseriesWriter, NestedSeriesReadBackExactlyAfterClose) {
    const fs::path path = freshFolder("rubble_test_io") / "timeseries.h5";
    const std::vector<std::string> names{"time", "energy/kinetic", "walls/floor/force_normal"};
    constexpr int kRows = 1000;
    {
        rubble::io::TimeseriesWriter writer(path, names);
        for (int r = 0; r < kRows; ++r) {
            const std::array<double, 3> row{seriesValue(0, r), seriesValue(1, r), seriesValue(2, r)};
            writer.append(row);
        }
        EXPECT_EQ(writer.rows(), static_cast<std::size_t>(kRows));
        EXPECT_TRUE(fs::exists(rubble::io::temporaryPath(path)));
        EXPECT_FALSE(fs::exists(path));
        writer.close();
        EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(path)));
        EXPECT_TRUE(fs::exists(path));
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (int s = 0; s < 3; ++s) {
        std::vector<double> values;
        const std::vector<hsize_t> dims = readDataset(file, names[s], H5T_NATIVE_DOUBLE, values);
        ASSERT_EQ(dims, std::vector<hsize_t>{kRows}) << names[s];
        for (int r = 0; r < kRows; ++r) ASSERT_EQ(values[r], seriesValue(s, r)) << names[s] << " row " << r;
    }
    H5Fclose(file);
}

TEST(TimeseriesWriter, DestructorClosesAndRenames) {
    const fs::path path = freshFolder("rubble_test_io") / "timeseries.h5";
    {
        rubble::io::TimeseriesWriter writer(path, {"a"});
        writer.append(std::array{1.0});
    }
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(path)));
}

TEST(TimeseriesWriter, WrongRowLengthThrows) {
    rubble::io::TimeseriesWriter writer(freshFolder("rubble_test_io") / "timeseries.h5", {"a", "b"});
    EXPECT_THROW(writer.append(std::array{1.0}), std::invalid_argument);
    EXPECT_THROW(writer.append(std::array{1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_EQ(writer.rows(), 0u);
}

TEST(TimeseriesWriter, UncreatableFileThrowsNamingIt) {
    const fs::path path = freshFolder("rubble_test_io") / "no_such_folder" / "timeseries.h5";
    try {
        rubble::io::TimeseriesWriter writer(path, {"a"});
        FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
}

TEST(FieldsWriter, SnapshotsReadBackAndXdmfIndexesThem) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    constexpr int kSnapshots = 3, kParticles = 5;
    const auto position = [](int s, int p) { return Eigen::Vector3d(p, s, 0.5 * p - s); };
    const auto velocity = [](int s, int p) { return Eigen::Vector3d(-p, 2.0 * s, 1.0e-3 * p); };
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        for (int s = 0; s < kSnapshots; ++s) {
            std::vector<Eigen::Vector3d> x, v, w;
            std::vector<double> radius;
            std::vector<std::uint32_t> id;
            for (int p = 0; p < kParticles; ++p) {
                x.push_back(position(s, p));
                v.push_back(velocity(s, p));
                w.push_back(Eigen::Vector3d::Constant(s + p));
                radius.push_back(0.01 * (p + 1));
                id.push_back(static_cast<std::uint32_t>(100 + p));
            }
            writer.writeParticles(0.1 * s, x, v, s == 1 ? std::span<const Eigen::Vector3d>{} : std::span{w},
                                  radius, id);
        }
        EXPECT_EQ(writer.snapshots(), static_cast<std::size_t>(kSnapshots));
        EXPECT_TRUE(fs::exists(rubble::io::temporaryPath(h5)));
        EXPECT_FALSE(fs::exists(h5));
        EXPECT_FALSE(fs::exists(xdmf));
        writer.close();
    }
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(h5)));
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(xdmf)));

    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (int s = 0; s < kSnapshots; ++s) {
        const std::string group = "/snapshot_00000" + std::to_string(s);
        std::vector<double> x, v, radius;
        std::vector<std::uint32_t> id;
        ASSERT_EQ(readDataset(file, group + "/position", H5T_NATIVE_DOUBLE, x),
                  (std::vector<hsize_t>{kParticles, 3}));
        ASSERT_EQ(readDataset(file, group + "/velocity", H5T_NATIVE_DOUBLE, v),
                  (std::vector<hsize_t>{kParticles, 3}));
        ASSERT_EQ(readDataset(file, group + "/radius", H5T_NATIVE_DOUBLE, radius),
                  std::vector<hsize_t>{kParticles});
        ASSERT_EQ(readDataset(file, group + "/id", H5T_NATIVE_UINT32, id), std::vector<hsize_t>{kParticles});
        EXPECT_EQ(H5Lexists(file, (group + "/angular_velocity").c_str(), H5P_DEFAULT) > 0, s != 1);
        for (const char* extra : {"/force", "/torque", "/contacts", "/contact_normal_force", "/walls"})
            EXPECT_LE(H5Lexists(file, (group + extra).c_str(), H5P_DEFAULT), 0) << extra << " only when asked";
        for (int p = 0; p < kParticles; ++p) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(x[3 * p + c], position(s, p)[c]);
                EXPECT_EQ(v[3 * p + c], velocity(s, p)[c]);
            }
            EXPECT_EQ(radius[p], 0.01 * (p + 1));
            EXPECT_EQ(id[p], static_cast<std::uint32_t>(100 + p));
        }
        double time = -1.0;
        const hid_t attribute = H5Aopen_by_name(file, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(attribute, 0);
        H5Aread(attribute, H5T_NATIVE_DOUBLE, &time);
        H5Aclose(attribute);
        EXPECT_EQ(time, 0.1 * s);
    }
    H5Fclose(file);

    const std::string text = readText(xdmf);
    EXPECT_NE(text.find("<Xdmf Version=\"3.0\""), std::string::npos);
    EXPECT_NE(text.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_EQ(countOf(text, "<Grid Name=\"snapshot_"), 3u);
    EXPECT_EQ(countOf(text, "TopologyType=\"Polyvertex\""), 3u);
    EXPECT_EQ(text.find("Spatial"), std::string::npos) << "particle-only steps are plain grids";
    EXPECT_EQ(countOf(text, "Name=\"angular_velocity\""), 2u);
    EXPECT_NE(text.find(">fields.h5:/snapshot_000002/position<"), std::string::npos);
    EXPECT_EQ(text.find(folder.string()), std::string::npos) << "HDF5 paths must be relative to the .xdmf";
}

TEST(FieldsWriter, MismatchedArraysThrow) {
    const fs::path folder = freshFolder("rubble_test_io");
    rubble::io::FieldsWriter writer(folder / "fields.h5", folder / "fields.xdmf");
    const std::vector<Eigen::Vector3d> two(2, Eigen::Vector3d::Zero()), three(3, Eigen::Vector3d::Zero());
    const std::vector<double> radius(2, 0.1);
    const std::vector<std::uint32_t> id{1, 2};
    EXPECT_THROW(writer.writeParticles(0.0, two, three, {}, radius, id), std::invalid_argument);
    EXPECT_THROW(writer.writeParticles(0.0, two, two, three, radius, id), std::invalid_argument);
    EXPECT_EQ(writer.snapshots(), 0u);
}

namespace {

/// One element of a parsed XML document.
struct XmlNode {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::vector<XmlNode> children;
    std::string text;

    /// The children named `tag` whose attribute `key` (if given) equals `value`.
    std::vector<const XmlNode*> all(const std::string& tag, const std::string& key = "",
                                    const std::string& value = "") const {
        std::vector<const XmlNode*> found;
        for (const XmlNode& c : children) {
            const auto it = c.attributes.find(key);
            if (c.name == tag && (key.empty() || (it != c.attributes.end() && it->second == value)))
                found.push_back(&c);
        }
        return found;
    }
    /// The one such child; throws when there is not exactly one.
    const XmlNode& one(const std::string& tag, const std::string& key = "", const std::string& value = "") const {
        const auto found = all(tag, key, value);
        if (found.size() != 1)
            throw std::runtime_error(name + " has " + std::to_string(found.size()) + " <" + tag + " " + key +
                                     "=\"" + value + "\">");
        return *found.front();
    }
    const std::string& at(const std::string& key) const { return attributes.at(key); }
};

/// Parses the XML subset the writers produce (elements, double-quoted attributes, text, <?...?>) into
/// its root element; throws std::runtime_error on unbalanced or unterminated tags.
XmlNode parseXml(const std::string& text) {
    XmlNode document;
    std::vector<XmlNode*> open{&document};  // ancestors of the next node; their children do not move
    const std::regex attribute(R"(([A-Za-z_]\w*)=\"([^\"]*)\")");
    for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at)) {
        const std::size_t end = text.find('>', at);
        if (end == std::string::npos) throw std::runtime_error("unterminated tag");
        std::string tag = text.substr(at + 1, end - at - 1);
        at = end + 1;
        if (tag.starts_with("/")) {
            if (open.size() < 2 || open.back()->name != tag.substr(1))
                throw std::runtime_error("unexpected <" + tag + ">");
            open.pop_back();
        } else if (!tag.starts_with("?")) {
            const bool empty = tag.ends_with("/");
            if (empty) tag.pop_back();
            XmlNode node;
            node.name = tag.substr(0, tag.find_first_of(" \t\n"));
            for (std::sregex_iterator it(tag.begin(), tag.end(), attribute), stop; it != stop; ++it)
                node.attributes[(*it)[1]] = (*it)[2];
            open.back()->children.push_back(std::move(node));
            if (!empty) open.push_back(&open.back()->children.back());
        }
        open.back()->text += text.substr(at, text.find('<', at) - at);  // text up to the next tag
    }
    if (open.size() != 1 || document.children.size() != 1) throw std::runtime_error("unbalanced document");
    return document.children.front();
}

/// Two hexahedra side by side on 3 x 2 x 2 nodes, plus two beams; at step 1 element 1 and beam 0
/// are eroded. Element 0 is uniaxial (sigma_vm = 2 MPa, p = -2/3 MPa), element 1 hydrostatic plus
/// shear (sigma_vm = sqrt(3) MPa, p = 0.5 MPa).
struct TwoHexahedra {
    std::vector<Eigen::Vector3d> x, u, v;
    std::vector<std::array<std::uint32_t, 8>> hexahedra;
    std::vector<std::uint8_t> alive{1, 1};
    std::vector<std::array<double, 6>> stress{{2.0e6, 0, 0, 0, 0, 0}, {-0.5e6, -0.5e6, -0.5e6, 1.0e6, 0, 0}};
    std::vector<double> plastic_strain, damage;
    std::vector<std::array<std::uint32_t, 2>> beams{{0, 1}, {4, 10}};
    std::vector<std::uint8_t> beam_alive{1, 1};
    std::vector<double> axial_force{-1.5e3, 2.5e3};

    explicit TwoHexahedra(int step) {
        const auto node = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 3 * (j + 2 * k); };
        for (int n = 0; n < 12; ++n) {
            const Eigen::Vector3d reference(0.5 * (n % 3), 0.5 * (n / 3 % 2), 0.5 * (n / 6));
            u.push_back(Eigen::Vector3d(1.0e-3 * n, -2.0e-3 * step, 3.0e-4 * n * step));
            x.push_back(reference + u.back());
            v.push_back(Eigen::Vector3d(step, n, -n));
        }
        for (std::uint32_t e = 0; e < 2; ++e)
            hexahedra.push_back({node(e, 0, 0), node(e + 1, 0, 0), node(e + 1, 1, 0), node(e, 1, 0),
                                 node(e, 0, 1), node(e + 1, 0, 1), node(e + 1, 1, 1), node(e, 1, 1)});
        plastic_strain = {0.01 * step, 0.02 + 0.01 * step};
        damage = {0.1 * step, 0.5 + 0.5 * step};
        if (step == 1) alive[1] = beam_alive[0] = 0;
    }
    rubble::io::MeshFields fields() const {
        return {x, u, v, hexahedra, alive, stress, plastic_strain, damage, beams, beam_alive, axial_force, false, {}, {}};
    }
};

double timeOf(hid_t file, const std::string& group) {
    double time = -1.0;
    const hid_t attribute = H5Aopen_by_name(file, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(attribute, 0) << group;
    H5Aread(attribute, H5T_NATIVE_DOUBLE, &time);
    H5Aclose(attribute);
    return time;
}

bool exists(hid_t file, const std::string& path) { return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0; }

}  // namespace

TEST(FieldsWriter, MeshSnapshotsReadBackAndErodedElementsLeaveTheAliveArrays) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        writer.writeMesh(0.0, TwoHexahedra(0).fields());
        writer.writeMesh(0.5, TwoHexahedra(1).fields());
        EXPECT_EQ(writer.snapshots(), 2u);
        EXPECT_FALSE(fs::exists(h5));
    }
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(h5)));

    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (int s = 0; s < 2; ++s) {
        const TwoHexahedra expected(s);
        const std::string group = "/snapshot_00000" + std::to_string(s), mesh = group + "/mesh/";
        EXPECT_EQ(timeOf(file, group), 0.5 * s);
        EXPECT_FALSE(exists(file, group + "/position")) << "a mesh-only scene writes no particles";
        std::vector<double> x, u, v, stress, plastic_strain, damage;
        ASSERT_EQ(readDataset(file, mesh + "position", H5T_NATIVE_DOUBLE, x), (std::vector<hsize_t>{12, 3}));
        ASSERT_EQ(readDataset(file, mesh + "displacement", H5T_NATIVE_DOUBLE, u), (std::vector<hsize_t>{12, 3}));
        ASSERT_EQ(readDataset(file, mesh + "velocity", H5T_NATIVE_DOUBLE, v), (std::vector<hsize_t>{12, 3}));
        for (int n = 0; n < 12; ++n) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(x[3 * n + c], expected.x[n][c]);
                EXPECT_EQ(u[3 * n + c], expected.u[n][c]);
                EXPECT_EQ(v[3 * n + c], expected.v[n][c]);
            }
        }
        std::vector<std::uint32_t> hexahedra, hexahedra_alive, element_id;
        std::vector<std::uint8_t> alive;
        ASSERT_EQ(readDataset(file, mesh + "hexahedra", H5T_NATIVE_UINT32, hexahedra),
                  (std::vector<hsize_t>{2, 8}));
        ASSERT_EQ(readDataset(file, mesh + "alive", H5T_NATIVE_UINT8, alive), std::vector<hsize_t>{2});
        ASSERT_EQ(readDataset(file, mesh + "stress", H5T_NATIVE_DOUBLE, stress), (std::vector<hsize_t>{2, 6}));
        ASSERT_EQ(readDataset(file, mesh + "plastic_strain", H5T_NATIVE_DOUBLE, plastic_strain),
                  std::vector<hsize_t>{2});
        ASSERT_EQ(readDataset(file, mesh + "damage", H5T_NATIVE_DOUBLE, damage), std::vector<hsize_t>{2});
        for (int e = 0; e < 2; ++e) {
            for (int k = 0; k < 8; ++k) EXPECT_EQ(hexahedra[8 * e + k], expected.hexahedra[e][k]);
            for (int k = 0; k < 6; ++k) EXPECT_EQ(stress[6 * e + k], expected.stress[e][k]);
            EXPECT_EQ(alive[e], expected.alive[e]);
            EXPECT_EQ(plastic_strain[e], expected.plastic_strain[e]);
            EXPECT_EQ(damage[e], expected.damage[e]);
        }
        for (const char* extra : {"eroded", "hexahedra_eroded", "element_id_eroded", "damage_eroded"})
            EXPECT_FALSE(exists(file, mesh + extra)) << extra << " only when asked";
        EXPECT_EQ(hexahedra[1], 1u);  // VTK order: 0-1-4-3 at the bottom of element 0
        EXPECT_EQ(hexahedra[3], 3u);
        EXPECT_EQ(hexahedra[4], 6u);

        // Alive elements only: at t = 0.5 element 1 is eroded, absent here but kept above with alive = 0.
        const hsize_t n_alive = s == 0 ? 2 : 1;
        ASSERT_EQ(readDataset(file, mesh + "hexahedra_alive", H5T_NATIVE_UINT32, hexahedra_alive),
                  (std::vector<hsize_t>{n_alive, 8}));
        ASSERT_EQ(readDataset(file, mesh + "element_id_alive", H5T_NATIVE_UINT32, element_id),
                  std::vector<hsize_t>{n_alive});
        std::vector<double> stress_alive, von_mises, pressure, plastic_alive, damage_alive;
        ASSERT_EQ(readDataset(file, mesh + "stress_tensor_alive", H5T_NATIVE_DOUBLE, stress_alive),
                  (std::vector<hsize_t>{n_alive, 9}));
        ASSERT_EQ(readDataset(file, mesh + "von_mises_alive", H5T_NATIVE_DOUBLE, von_mises),
                  std::vector<hsize_t>{n_alive});
        ASSERT_EQ(readDataset(file, mesh + "pressure_alive", H5T_NATIVE_DOUBLE, pressure),
                  std::vector<hsize_t>{n_alive});
        ASSERT_EQ(readDataset(file, mesh + "plastic_strain_alive", H5T_NATIVE_DOUBLE, plastic_alive),
                  std::vector<hsize_t>{n_alive});
        ASSERT_EQ(readDataset(file, mesh + "damage_alive", H5T_NATIVE_DOUBLE, damage_alive),
                  std::vector<hsize_t>{n_alive});
        const std::array<double, 2> expected_von_mises{2.0e6, std::sqrt(3.0) * 1.0e6};
        const std::array<double, 2> expected_pressure{-2.0e6 / 3.0, 0.5e6};
        for (hsize_t a = 0; a < n_alive; ++a) {
            EXPECT_EQ(element_id[a], a);
            for (int k = 0; k < 8; ++k) EXPECT_EQ(hexahedra_alive[8 * a + k], expected.hexahedra[a][k]);
            // The full tensor row by row from xx yy zz xy yz zx: xx xy xz / yx yy yz / zx zy zz.
            const auto& t = expected.stress[a];
            const std::array<double, 9> full{t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2]};
            for (int k = 0; k < 9; ++k) EXPECT_EQ(stress_alive[9 * a + k], full[k]) << "component " << k;
            EXPECT_NEAR(von_mises[a], expected_von_mises[a], 1.0e-9 * expected_von_mises[a]);
            EXPECT_NEAR(pressure[a], expected_pressure[a], 1.0e-9 * std::abs(expected_pressure[a]));
            EXPECT_EQ(plastic_alive[a], expected.plastic_strain[a]);
            EXPECT_EQ(damage_alive[a], expected.damage[a]);
        }

        // Beams: beam 0 is eroded at t = 0.5.
        std::vector<std::uint32_t> beams, beams_alive, beam_id;
        std::vector<std::uint8_t> beam_alive;
        std::vector<double> force, force_alive;
        ASSERT_EQ(readDataset(file, mesh + "beams", H5T_NATIVE_UINT32, beams), (std::vector<hsize_t>{2, 2}));
        ASSERT_EQ(readDataset(file, mesh + "beam_alive", H5T_NATIVE_UINT8, beam_alive), std::vector<hsize_t>{2});
        ASSERT_EQ(readDataset(file, mesh + "beam_axial_force", H5T_NATIVE_DOUBLE, force), std::vector<hsize_t>{2});
        EXPECT_EQ(beams, (std::vector<std::uint32_t>{0, 1, 4, 10}));
        EXPECT_EQ(beam_alive, (std::vector<std::uint8_t>{static_cast<std::uint8_t>(s == 0), 1}));
        EXPECT_EQ(force, expected.axial_force);
        ASSERT_EQ(readDataset(file, mesh + "beams_alive", H5T_NATIVE_UINT32, beams_alive),
                  (std::vector<hsize_t>{n_alive, 2}));
        ASSERT_EQ(readDataset(file, mesh + "beam_axial_force_alive", H5T_NATIVE_DOUBLE, force_alive),
                  std::vector<hsize_t>{n_alive});
        ASSERT_EQ(readDataset(file, mesh + "beam_id_alive", H5T_NATIVE_UINT32, beam_id),
                  std::vector<hsize_t>{n_alive});
        if (s == 1) {
            EXPECT_EQ(beams_alive, (std::vector<std::uint32_t>{4, 10}));
            EXPECT_EQ(force_alive, std::vector<double>{2.5e3});
            EXPECT_EQ(beam_id, std::vector<std::uint32_t>{1});
        }
    }
    H5Fclose(file);

    const std::string text = readText(xdmf);
    EXPECT_EQ(text.find(folder.string()), std::string::npos) << "HDF5 paths must be relative to the .xdmf";
    EXPECT_EQ(text.find("Polyvertex"), std::string::npos) << "a mesh-only scene has no particle grid";
    const XmlNode root = parseXml(text);
    ASSERT_EQ(root.name, "Xdmf");
    const XmlNode& temporal = root.one("Domain").one("Grid");
    EXPECT_EQ(temporal.at("CollectionType"), "Temporal");
    ASSERT_EQ(temporal.children.size(), 2u);
    for (int s = 0; s < 2; ++s) {
        const std::string mesh = "fields.h5:/snapshot_00000" + std::to_string(s) + "/mesh/";
        const std::string n_alive = s == 0 ? "2" : "1";
        const XmlNode& step = temporal.children[s];
        EXPECT_EQ(step.name, "Grid");
        EXPECT_EQ(step.at("GridType"), "Collection");
        EXPECT_EQ(step.at("CollectionType"), "Spatial");
        EXPECT_EQ(std::stod(step.one("Time").at("Value")), 0.5 * s);
        EXPECT_EQ(step.all("Grid").size(), 2u);

        const XmlNode& solid = step.one("Grid", "Name", "hexahedra");
        const XmlNode& topology = solid.one("Topology");
        EXPECT_EQ(topology.at("TopologyType"), "Hexahedron");
        EXPECT_EQ(topology.at("NumberOfElements"), n_alive);
        EXPECT_EQ(topology.one("DataItem").at("Dimensions"), n_alive + " 8");
        EXPECT_EQ(topology.one("DataItem").text, mesh + "hexahedra_alive");
        EXPECT_EQ(solid.one("Geometry").one("DataItem").text, mesh + "position");
        EXPECT_EQ(solid.one("Geometry").one("DataItem").at("Dimensions"), "12 3");
        for (const char* name : {"displacement", "velocity"})
            EXPECT_EQ(solid.one("Attribute", "Name", name).at("Center"), "Node") << name;
        for (const char* name : {"stress", "von_mises", "pressure", "plastic_strain", "damage", "element_id"}) {
            const XmlNode& attribute = solid.one("Attribute", "Name", name);
            EXPECT_EQ(attribute.at("Center"), "Cell") << name;
            EXPECT_TRUE(attribute.one("DataItem").at("Dimensions").starts_with(n_alive)) << name;
        }
        EXPECT_EQ(solid.one("Attribute", "Name", "stress").at("AttributeType"), "Tensor");
        EXPECT_EQ(solid.one("Attribute", "Name", "stress").one("DataItem").at("Dimensions"), n_alive + " 9");
        EXPECT_TRUE(step.all("Grid", "Name", "eroded").empty()) << "eroded elements only when asked";

        const XmlNode& frame = step.one("Grid", "Name", "beams");
        EXPECT_EQ(frame.one("Topology").at("TopologyType"), "Polyline");
        EXPECT_EQ(frame.one("Topology").at("NodesPerElement"), "2");
        EXPECT_EQ(frame.one("Topology").at("NumberOfElements"), n_alive);
        EXPECT_EQ(frame.one("Topology").one("DataItem").text, mesh + "beams_alive");
        EXPECT_EQ(frame.one("Geometry").one("DataItem").text, mesh + "position") << "one node dataset for both";
        EXPECT_EQ(frame.one("Attribute", "Name", "axial_force").at("Center"), "Cell");
    }
}

TEST(FieldsWriter, ParticlesAndMeshAtOneTimeShareOneSnapshotInEitherOrder) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    const std::vector<Eigen::Vector3d> x{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, v(3, Eigen::Vector3d::Zero());
    const std::vector<double> radius(3, 0.05);
    const std::vector<std::uint32_t> id{7, 8, 9};
    const TwoHexahedra mesh(0);
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        writer.writeMesh(0.0, mesh.fields());
        writer.writeParticles(0.0, x, v, {}, radius, id);
        writer.writeParticles(0.1, x, v, {}, radius, id);
        writer.writeMesh(0.1, mesh.fields());
        EXPECT_EQ(writer.snapshots(), 2u);
    }
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_FALSE(exists(file, "/snapshot_000002"));
    for (int s = 0; s < 2; ++s) {
        const std::string group = "/snapshot_00000" + std::to_string(s);
        EXPECT_EQ(timeOf(file, group), 0.1 * s);
        std::vector<double> particles, nodes;
        EXPECT_EQ(readDataset(file, group + "/position", H5T_NATIVE_DOUBLE, particles),
                  (std::vector<hsize_t>{3, 3}));
        EXPECT_EQ(readDataset(file, group + "/mesh/position", H5T_NATIVE_DOUBLE, nodes),
                  (std::vector<hsize_t>{12, 3}));
    }
    H5Fclose(file);

    const XmlNode temporal = parseXml(readText(xdmf)).one("Domain").one("Grid");
    ASSERT_EQ(temporal.children.size(), 2u);
    for (const XmlNode& step : temporal.children) {
        EXPECT_EQ(step.at("CollectionType"), "Spatial");
        EXPECT_EQ(step.all("Grid").size(), 3u);
        const XmlNode& particles = step.one("Grid", "Name", "particles");
        EXPECT_EQ(particles.one("Topology").at("TopologyType"), "Polyvertex");
        EXPECT_EQ(particles.one("Topology").at("NumberOfElements"), "3");
        EXPECT_TRUE(particles.all("Time").empty()) << "the time is the collection's";
        EXPECT_EQ(step.one("Grid", "Name", "hexahedra").one("Topology").at("NumberOfElements"), "2");
    }
}

TEST(FieldsWriter, MismatchedMeshArraysThrowNamingTheField) {
    const fs::path folder = freshFolder("rubble_test_io");
    rubble::io::FieldsWriter writer(folder / "fields.h5", folder / "fields.xdmf");
    const auto expectRefused = [&](const TwoHexahedra& mesh, const std::string& field) {
        try {
            writer.writeMesh(0.0, mesh.fields());
            ADD_FAILURE() << "expected std::invalid_argument for " << field;
        } catch (const std::invalid_argument& error) {
            EXPECT_NE(std::string(error.what()).find("mesh." + field), std::string::npos) << error.what();
        }
    };
    const auto with = [](auto change) {
        TwoHexahedra mesh(0);
        change(mesh);
        return mesh;
    };
    expectRefused(with([](TwoHexahedra& m) { m.u.pop_back(); }), "displacement");
    expectRefused(with([](TwoHexahedra& m) { m.v.push_back({}); }), "velocity");
    expectRefused(with([](TwoHexahedra& m) { m.alive.pop_back(); }), "alive");
    expectRefused(with([](TwoHexahedra& m) { m.stress.pop_back(); }), "stress");
    expectRefused(with([](TwoHexahedra& m) { m.plastic_strain.push_back(0); }), "plastic_strain");
    expectRefused(with([](TwoHexahedra& m) { m.damage.clear(); }), "damage");
    expectRefused(with([](TwoHexahedra& m) { m.beam_alive.pop_back(); }), "beam_alive");
    expectRefused(with([](TwoHexahedra& m) { m.axial_force.push_back(0); }), "beam_axial_force");
    expectRefused(with([](TwoHexahedra& m) { m.hexahedra[1][6] = 12; }), "hexahedra[1]");
    expectRefused(with([](TwoHexahedra& m) { m.beams[0][1] = 99; }), "beams[0]");
    EXPECT_EQ(writer.snapshots(), 0u);
    EXPECT_NO_THROW(writer.close());
}

namespace {

/// The string attribute "name" of a group.
std::string nameOf(hid_t file, const std::string& group) {
    const hid_t attribute = H5Aopen_by_name(file, group.c_str(), "name", H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(attribute, 0) << group;
    const hid_t type = H5Aget_type(attribute);
    std::string text(H5Tget_size(type), '\0');
    H5Aread(attribute, type, text.data());
    H5Tclose(type);
    H5Aclose(attribute);
    return text.substr(0, text.find('\0'));
}

/// Three particles, two contacts among them and two walls (a unit square, one triangle).
struct ParticleExtras {
    std::vector<Eigen::Vector3d> x{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, v{3, Eigen::Vector3d::Zero()};
    std::vector<Eigen::Vector3d> force{{1, 2, 3}, {-4, 5, -6}, {7, -8, 9}}, torque{{0.1, 0, 0}, {0, 0.2, 0}, {0, 0, 0.3}};
    std::vector<double> radius{0.6, 0.6, 0.6};
    std::vector<std::uint32_t> id{10, 11, 12};
    std::vector<std::array<std::uint32_t, 2>> pairs{{0, 1}, {2, 1}};
    std::vector<double> normal_force{1.5, 2.5};
    std::vector<Eigen::Vector3d> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, roof{{0, 0, 2}, {1, 0, 2}, {0, 1, 2}};
    std::vector<std::array<std::uint32_t, 3>> square_triangles{{0, 1, 2}, {0, 2, 3}}, roof_triangles{{0, 1, 2}};
    std::vector<rubble::io::WallSurface> walls() const {
        return {{"floor", square, square_triangles}, {"a<b & \"c\"", roof, roof_triangles}};
    }
};

}  // namespace

TEST(FieldsWriter, ParticleForcesContactsAndWallsReadBackAndGetTheirGrids) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    const ParticleExtras e;
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        writer.writeParticles(0.0, e.x, e.v, {}, e.radius, e.id);
        writer.writeParticleForces(0.0, e.force, e.torque);
        writer.writeContacts(0.0, e.pairs, e.normal_force);
        writer.writeWalls(0.0, e.walls());
        writer.writeParticles(0.5, e.x, e.v, {}, e.radius, e.id);  // a step with particles only
        EXPECT_EQ(writer.snapshots(), 2u);
    }
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    std::vector<double> force, torque, normal_force, square, roof;
    std::vector<std::uint32_t> pairs, square_triangles, roof_triangles;
    ASSERT_EQ(readDataset(file, "/snapshot_000000/force", H5T_NATIVE_DOUBLE, force), (std::vector<hsize_t>{3, 3}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/torque", H5T_NATIVE_DOUBLE, torque), (std::vector<hsize_t>{3, 3}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/contacts", H5T_NATIVE_UINT32, pairs), (std::vector<hsize_t>{2, 2}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/contact_normal_force", H5T_NATIVE_DOUBLE, normal_force),
              std::vector<hsize_t>{2});
    for (int p = 0; p < 3; ++p)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(force[3 * p + c], e.force[p][c]);
            EXPECT_EQ(torque[3 * p + c], e.torque[p][c]);
        }
    EXPECT_EQ(pairs, (std::vector<std::uint32_t>{0, 1, 2, 1}));
    EXPECT_EQ(normal_force, e.normal_force);
    ASSERT_EQ(readDataset(file, "/snapshot_000000/walls/wall_0/vertices", H5T_NATIVE_DOUBLE, square),
              (std::vector<hsize_t>{4, 3}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/walls/wall_0/triangles", H5T_NATIVE_UINT32, square_triangles),
              (std::vector<hsize_t>{2, 3}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/walls/wall_1/vertices", H5T_NATIVE_DOUBLE, roof),
              (std::vector<hsize_t>{3, 3}));
    ASSERT_EQ(readDataset(file, "/snapshot_000000/walls/wall_1/triangles", H5T_NATIVE_UINT32, roof_triangles),
              (std::vector<hsize_t>{1, 3}));
    EXPECT_EQ(square_triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(square[3 * 2 + 0], 1.0);
    EXPECT_EQ(roof[3 * 2 + 2], 2.0);
    EXPECT_EQ(nameOf(file, "/snapshot_000000/walls/wall_0"), "floor");
    EXPECT_EQ(nameOf(file, "/snapshot_000000/walls/wall_1"), "a<b & \"c\"");
    for (const char* extra : {"/force", "/contacts", "/walls"})
        EXPECT_FALSE(exists(file, std::string("/snapshot_000001") + extra)) << extra;
    H5Fclose(file);

    const XmlNode temporal = parseXml(readText(xdmf)).one("Domain").one("Grid");
    ASSERT_EQ(temporal.children.size(), 2u);
    const XmlNode& step = temporal.children[0];
    EXPECT_EQ(step.at("CollectionType"), "Spatial");
    EXPECT_EQ(step.all("Grid").size(), 4u) << "particles, contacts, two walls";
    const XmlNode& particles = step.one("Grid", "Name", "particles");
    for (const char* name : {"force", "torque"}) {
        const XmlNode& attribute = particles.one("Attribute", "Name", name);
        EXPECT_EQ(attribute.at("AttributeType"), "Vector");
        EXPECT_EQ(attribute.at("Center"), "Node");
        EXPECT_EQ(attribute.one("DataItem").text, std::string("fields.h5:/snapshot_000000/") + name);
    }
    const XmlNode& contacts = step.one("Grid", "Name", "contacts");
    EXPECT_EQ(contacts.one("Topology").at("TopologyType"), "Polyline");
    EXPECT_EQ(contacts.one("Topology").at("NodesPerElement"), "2");
    EXPECT_EQ(contacts.one("Topology").at("NumberOfElements"), "2");
    EXPECT_EQ(contacts.one("Geometry").one("DataItem").text, "fields.h5:/snapshot_000000/position")
            << "the pairs join the particle centres";
    EXPECT_EQ(contacts.one("Attribute", "Name", "normal_force").at("Center"), "Cell");
    const XmlNode& floor = step.one("Grid", "Name", "floor");
    EXPECT_EQ(floor.one("Topology").at("TopologyType"), "Triangle");
    EXPECT_EQ(floor.one("Topology").at("NumberOfElements"), "2");
    EXPECT_EQ(floor.one("Geometry").one("DataItem").at("Dimensions"), "4 3");
    EXPECT_EQ(step.one("Grid", "Name", "a&lt;b &amp; &quot;c&quot;").one("Topology").at("NumberOfElements"), "1")
            << "wall names are escaped";
    const XmlNode& later = temporal.children[1];
    EXPECT_EQ(later.all("Grid").size(), 1u) << "a step with particles only has only their grid";
    EXPECT_TRUE(later.one("Grid", "Name", "particles").all("Attribute", "Name", "force").empty());
}

TEST(FieldsWriter, ForcesAndContactsGoWithTheParticlesOfTheirTime) {
    const fs::path folder = freshFolder("rubble_test_io");
    rubble::io::FieldsWriter writer(folder / "fields.h5", folder / "fields.xdmf");
    const ParticleExtras e;
    EXPECT_THROW(writer.writeParticleForces(0.0, e.force, e.torque), std::logic_error) << "no particles yet";
    EXPECT_THROW(writer.writeContacts(0.0, e.pairs, e.normal_force), std::logic_error);
    writer.writeParticles(0.0, e.x, e.v, {}, e.radius, e.id);
    EXPECT_THROW(writer.writeContacts(0.1, e.pairs, e.normal_force), std::logic_error) << "no particles at 0.1";
    const std::vector<Eigen::Vector3d> two(2, Eigen::Vector3d::Zero());
    EXPECT_THROW(writer.writeParticleForces(0.0, two, e.torque), std::invalid_argument);
    EXPECT_THROW(writer.writeContacts(0.0, e.pairs, std::vector<double>{1.0}), std::invalid_argument);
    const std::vector<std::array<std::uint32_t, 2>> beyond{{0, 3}};
    EXPECT_THROW(writer.writeContacts(0.0, beyond, std::vector<double>{1.0}), std::invalid_argument);
    writer.writeParticleForces(0.0, e.force, e.torque);
    EXPECT_THROW(writer.writeParticleForces(0.0, e.force, e.torque), std::logic_error) << "twice";
    const std::vector<std::array<std::uint32_t, 3>> bad{{0, 1, 4}};
    const std::vector<rubble::io::WallSurface> walls{{"w", e.square, bad}};
    EXPECT_THROW(writer.writeWalls(0.0, walls), std::invalid_argument);
    EXPECT_EQ(writer.snapshots(), 1u);
    EXPECT_NO_THROW(writer.close());
}

TEST(FieldsWriter, ErodedElementsWhenAskedGetTheFlagAndTheirOwnGrid) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        for (int step = 0; step < 2; ++step) {
            const TwoHexahedra mesh(step);  // element 1 is eroded at step 1
            rubble::io::MeshFields fields = mesh.fields();
            fields.eroded = true;
            writer.writeMesh(0.5 * step, fields);
        }
    }
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (int step = 0; step < 2; ++step) {
        const TwoHexahedra expected(step);
        const std::string mesh = "/snapshot_00000" + std::to_string(step) + "/mesh/";
        const hsize_t n_eroded = step;
        std::vector<std::uint8_t> eroded;
        std::vector<std::uint32_t> hexahedra, element_id;
        std::vector<double> damage, plastic_strain;
        ASSERT_EQ(readDataset(file, mesh + "eroded", H5T_NATIVE_UINT8, eroded), std::vector<hsize_t>{2});
        EXPECT_EQ(eroded, (std::vector<std::uint8_t>{0, static_cast<std::uint8_t>(step)}));
        ASSERT_EQ(readDataset(file, mesh + "hexahedra_eroded", H5T_NATIVE_UINT32, hexahedra),
                  (std::vector<hsize_t>{n_eroded, 8}));
        ASSERT_EQ(readDataset(file, mesh + "element_id_eroded", H5T_NATIVE_UINT32, element_id),
                  std::vector<hsize_t>{n_eroded});
        ASSERT_EQ(readDataset(file, mesh + "damage_eroded", H5T_NATIVE_DOUBLE, damage), std::vector<hsize_t>{n_eroded});
        ASSERT_EQ(readDataset(file, mesh + "plastic_strain_eroded", H5T_NATIVE_DOUBLE, plastic_strain),
                  std::vector<hsize_t>{n_eroded});
        if (step == 1) {
            EXPECT_EQ(element_id, std::vector<std::uint32_t>{1});
            EXPECT_EQ(hexahedra, std::vector<std::uint32_t>(expected.hexahedra[1].begin(), expected.hexahedra[1].end()));
            EXPECT_EQ(damage, std::vector<double>{expected.damage[1]});
            EXPECT_EQ(plastic_strain, std::vector<double>{expected.plastic_strain[1]});
        }
    }
    H5Fclose(file);
    const XmlNode temporal = parseXml(readText(xdmf)).one("Domain").one("Grid");
    ASSERT_EQ(temporal.children.size(), 2u);
    EXPECT_TRUE(temporal.children[0].all("Grid", "Name", "eroded").empty()) << "nothing eroded yet: no grid";
    const XmlNode& eroded = temporal.children[1].one("Grid", "Name", "eroded");
    EXPECT_EQ(eroded.one("Topology").at("TopologyType"), "Hexahedron");
    EXPECT_EQ(eroded.one("Topology").at("NumberOfElements"), "1");
    EXPECT_EQ(eroded.one("Geometry").one("DataItem").text, "fields.h5:/snapshot_000001/mesh/position");
    for (const char* name : {"element_id", "damage", "plastic_strain"})
        EXPECT_EQ(eroded.one("Attribute", "Name", name).at("Center"), "Cell") << name;
    EXPECT_EQ(temporal.children[1].one("Grid", "Name", "hexahedra").one("Topology").at("NumberOfElements"), "1");
}

TEST(AtomicFile, ReplacesExistingFileAndLeavesNoTemporary) {
    const fs::path path = freshFolder("rubble_test_io") / "summary.json";
    rubble::io::writeFileAtomically(path, "old contents that are longer than the new ones");
    rubble::io::writeFileAtomically(path, "{\"stable\": true}\n");
    EXPECT_EQ(readText(path), "{\"stable\": true}\n");
    EXPECT_FALSE(fs::exists(rubble::io::temporaryPath(path)));
}

TEST(AtomicFile, UnwritableFolderThrows) {
    const fs::path path = freshFolder("rubble_test_io") / "no_such_folder" / "scene.toml";
    EXPECT_THROW(rubble::io::writeFileAtomically(path, "x"), std::runtime_error);
}

TEST(FieldsWriter, EnergyDensitiesWhenGivenGoWithTheAliveElementsAndTheirGrid) {
    const fs::path folder = freshFolder("rubble_test_io");
    const fs::path h5 = folder / "fields.h5", xdmf = folder / "fields.xdmf";
    const std::vector<double> internal{4.0e3, 7.0e3}, hourglass{250.0, 900.0};
    {
        rubble::io::FieldsWriter writer(h5, xdmf);
        writer.writeMesh(0.0, TwoHexahedra(0).fields());  // none given: none written
        const TwoHexahedra mesh(1);                        // element 1 is eroded
        rubble::io::MeshFields fields = mesh.fields();
        fields.internal_density = internal;
        fields.hourglass_density = hourglass;
        writer.writeMesh(0.5, fields);
        rubble::io::MeshFields short_hourglass = fields;
        short_hourglass.hourglass_density = std::span<const double>(hourglass).first(1);
        EXPECT_THROW(writer.writeMesh(1.0, short_hourglass), std::invalid_argument);
    }
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_FALSE(exists(file, "/snapshot_000000/mesh/hourglass_energy_density_alive"));
    std::vector<double> ie, hg;
    ASSERT_EQ(readDataset(file, "/snapshot_000001/mesh/internal_energy_density_alive", H5T_NATIVE_DOUBLE, ie),
              std::vector<hsize_t>{1});
    ASSERT_EQ(readDataset(file, "/snapshot_000001/mesh/hourglass_energy_density_alive", H5T_NATIVE_DOUBLE, hg),
              std::vector<hsize_t>{1});
    EXPECT_EQ(ie, std::vector<double>{4.0e3});
    EXPECT_EQ(hg, std::vector<double>{250.0});
    H5Fclose(file);
    const std::string text = readText(xdmf);
    EXPECT_NE(text.find("Name=\"hourglass_energy_density\""), std::string::npos);
    EXPECT_NE(text.find("Name=\"internal_energy_density\""), std::string::npos);
}

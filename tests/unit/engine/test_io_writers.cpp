// Output writers: timeseries.h5 and fields.h5/.xdmf read back with the HDF5 C API; atomic replacement.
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
#include <cstdint>
#include <fstream>
#include <sstream>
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

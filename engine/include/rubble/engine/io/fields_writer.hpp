// fields.h5 + fields.xdmf: particle snapshots over time that ParaView opens through the .xdmf.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>

namespace rubble::io {

/// Particle snapshots for ParaView: fields.h5 holds one group per snapshot "/snapshot_000000", ...
/// with datasets position (n x 3 double), velocity (n x 3), angular_velocity (n x 3, optional:
/// empty span = skip), radius (n), id (n, uint32) and an attribute "time"; fields.xdmf (XDMF 3,
/// written at close) is a temporal collection of Polyvertex grids pointing at those datasets by a
/// path relative to the .xdmf's folder, so the run directory can be moved. Both files are written
/// under "<name>.tmp" and renamed by close(). Throws std::runtime_error naming the file when
/// HDF5 fails.
class FieldsWriter {
public:
    FieldsWriter(const std::filesystem::path& h5_path, const std::filesystem::path& xdmf_path);
    ~FieldsWriter();  // closes (and renames) if close() was not called; never throws
    FieldsWriter(const FieldsWriter&) = delete;
    FieldsWriter& operator=(const FieldsWriter&) = delete;

    /// All spans hold one entry per particle (angular_velocity may be empty); else std::invalid_argument.
    void writeParticles(double time, std::span<const Eigen::Vector3d> position,
                        std::span<const Eigen::Vector3d> velocity,
                        std::span<const Eigen::Vector3d> angular_velocity, std::span<const double> radius,
                        std::span<const std::uint32_t> id);
    /// Closes fields.h5, writes fields.xdmf and renames both; later calls do nothing.
    void close();
    std::size_t snapshots() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubble::io

// FeMesh assembly: parts of hexahedra with their state arrays and lumped mass rho V0 / 8 per node.
#include "rubble/engine/fem/fe_mesh.hpp"

#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/engine/fem/thickness_axes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rubble {

namespace {

/// Sizes the two-point state to every hexahedron (new ones: no thin axis, zero state).
void allocatePointState(Hexahedra& h) {
    const std::size_t n = h.size();
    h.thickness_axis.resize(n, fem::kNoThicknessAxis);
    h.point_stress.resize(2 * n, materials::SymTensor{});
    h.point_plastic_strain.resize(2 * n, 0.0);
    h.point_damage.resize(2 * n, 0.0);
    h.point_eroded.resize(2 * n, 0);
    h.history_upper.resize(h.history.size(), 0.0);
}

}  // namespace

Index FeMesh::addSolidPart(const std::string& name, const SolidMaterialModel& material, const HourglassControl& hourglass,
                           const std::vector<std::array<Index, 8>>& elements, Component component) {
    Hexahedra& h = hexahedra;
    SolidPart part{name, 0, 0, material, {}, 0, 0};
    part.hourglass = hourglass;
    part.begin = static_cast<Index>(h.size());
    part.end = static_cast<Index>(h.size() + elements.size());
    part.history_stride = std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kHistory; }, material);
    part.history_offset = h.history.size();
    const double rho = density(material);
    for (std::size_t e = 0; e < elements.size(); ++e) {
        fem::NodeValues x;
        for (int n = 0; n < 8; ++n) {
            if (elements[e][n] >= nodes.size())
                throw std::invalid_argument("part '" + name + "': element " + std::to_string(e) + " refers to node " +
                                            std::to_string(elements[e][n]) + " past the " +
                                            std::to_string(nodes.size()) + " nodes");
            for (int i = 0; i < 3; ++i) x[i][n] = nodes.x0[elements[e][n]][i];
        }
        const double volume = fem::hexGradients(x).volume;
        if (!(volume > 0.0))
            throw std::invalid_argument("part '" + name + "': element " + std::to_string(e) +
                                        " has a non-positive volume (inverted or degenerate; nodes must follow the "
                                        "LS-DYNA order, 0-3 the bottom face counter-clockwise seen from above)");
        h.nodes.push_back(elements[e]);
        h.part.push_back(static_cast<std::uint16_t>(solid_parts.size()));
        h.component.push_back(static_cast<std::uint8_t>(component));
        h.alive.push_back(1);
        h.stress.push_back({});
        h.hourglass.push_back({});
        h.volume0.push_back(volume);
        h.plastic_strain.push_back(0.0);
        h.damage.push_back(0.0);
        h.internal_energy.push_back(0.0);
        h.hourglass_energy.push_back(0.0);
        h.erode_flag.push_back(0);
        for (Index k : elements[e]) nodes.mass[k] += 0.125 * rho * volume;
    }
    h.history.resize(h.history.size() + elements.size() * part.history_stride, 0.0);
    if (!h.thickness_axis.empty()) allocatePointState(h);
    if (!h.full_slot.empty()) h.full_slot.resize(h.size(), -1);
    solid_parts.push_back(std::move(part));
    return static_cast<Index>(solid_parts.size() - 1);
}

std::size_t FeMesh::useThicknessPoints(Index part_index) {
    SolidPart& part = solid_parts.at(part_index);
    Hexahedra& h = hexahedra;
    for (Index e = part.begin; e != part.end; ++e)
        if (h.stress[e] != materials::SymTensor{})
            throw std::invalid_argument("part '" + part.name + "': two points through the thickness must be chosen before the first step");
    allocatePointState(h);
    const std::vector<std::uint8_t> axes = fem::thicknessAxes(*this, part_index);
    std::copy(axes.begin(), axes.end(), h.thickness_axis.begin() + part.begin);
    part.thickness_points = 2;
    return static_cast<std::size_t>(std::count_if(axes.begin(), axes.end(), [](std::uint8_t a) { return a != fem::kNoThicknessAxis; }));
}

void FeMesh::useFullIntegration(Index part_index, double damage, double hourglass_density) {
    SolidPart& part = solid_parts.at(part_index);
    if (!(damage > 0.0 && damage <= 1.0))
        throw std::invalid_argument("part '" + part.name + "': full_integration_damage must be in (0, 1]");
    if (!(hourglass_density >= 0.0) || !std::isfinite(hourglass_density))
        throw std::invalid_argument("part '" + part.name + "': full_integration_hourglass must be >= 0 and finite");
    if (part.thickness_points == 2)
        throw std::invalid_argument("part '" + part.name +
                                    "': full integration on damage and two points through the thickness cannot be combined");
    hexahedra.full_slot.resize(hexahedra.size(), -1);
    part.full_integration_damage = damage;
    part.full_integration_hourglass = hourglass_density;
}

void FeMesh::switchToFullIntegration(Index e) {
    Hexahedra& h = hexahedra;
    if (e >= h.size() || h.full_slot.empty() || h.full_slot[e] >= 0 || !h.alive[e])
        throw std::logic_error("hexahedron " + std::to_string(e) + " cannot switch to eight points");
    const SolidPart& part = solid_parts[h.part[e]];
    if (!(part.full_integration_damage <= 1.0))
        throw std::logic_error("hexahedron " + std::to_string(e) + ": its part does not switch to eight points");
    const auto k = static_cast<std::int32_t>(h.full_history_offset.size());
    h.full_slot[e] = k;
    h.full_history_offset.push_back(h.full_history.size());
    h.full_mode.push_back({});
    const std::size_t h0 = part.history_offset + (e - part.begin) * part.history_stride;
    for (int p = 0; p < 8; ++p) {
        h.full_stress.push_back(h.stress[e]);
        h.full_plastic_strain.push_back(h.plastic_strain[e]);
        h.full_damage.push_back(h.damage[e]);
        h.full_failed.push_back(0);
        h.full_history.insert(h.full_history.end(), h.history.begin() + h0, h.history.begin() + h0 + part.history_stride);
    }
    h.hourglass[e] = {};
}

namespace fem {
ElementEnergies elementEnergies(const FeMesh& mesh) {
    ElementEnergies out;
    const Hexahedra& h = mesh.hexahedra;
    for (std::size_t e = 0; e < h.size(); ++e)
        if (h.alive[e]) {
            out.internal += h.internal_energy[e];
            out.hourglass += h.hourglass_energy[e];
        }
    const Beams& b = mesh.beams;
    for (std::size_t e = 0; e < b.size(); ++e)
        if (b.alive[e]) out.internal += b.internal_energy[e];
    return out;
}
}  // namespace fem

}  // namespace rubble

// Thin natural axis of each hexahedron of a part: runs across opposite faces (thickness_axes.hpp).
#include "rubble/engine/fem/thickness_axes.hpp"

#include "rubble/engine/fem/hex8_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rubble::fem {

namespace {

/// kHexFaces index of the face at natural coordinate -1 and +1 of each axis.
constexpr int kAxisFaces[3][2] = {{5, 3}, {2, 4}, {0, 1}};

int axisOfFace(int face) {
    for (int d = 0; d < 3; ++d)
        if (kAxisFaces[d][0] == face || kAxisFaces[d][1] == face) return d;
    return -1;
}

using FaceKey = std::array<Index, 4>;

FaceKey faceKey(const std::array<Index, 8>& conn, int face) {
    FaceKey k;
    for (int i = 0; i < 4; ++i) k[i] = conn[kHexFaces[face][i]];
    std::sort(k.begin(), k.end());
    return k;
}

}  // namespace

std::vector<std::uint8_t> thicknessAxes(const FeMesh& mesh, Index part_index) {
    const SolidPart& part = mesh.solid_parts.at(part_index);
    const Hexahedra& hex = mesh.hexahedra;
    const std::size_t n = part.end - part.begin;
    // Each element's extent along its axes, and the face -> (element, face) map of the part.
    std::vector<std::array<double, 3>> extent(n);
    std::map<FaceKey, std::vector<std::pair<Index, int>>> faces;
    for (std::size_t k = 0; k < n; ++k) {
        const Index e = part.begin + static_cast<Index>(k);
        NodeValues x;
        for (int c = 0; c < 8; ++c)
            for (int i = 0; i < 3; ++i) x[i][c] = mesh.nodes.x[hex.nodes[e][c]][i];
        const HexGradients g = hexGradients(x);
        for (int d = 0; d < 3; ++d) extent[k][d] = 2.0 * std::sqrt(detail::dot(g.axes[d], g.axes[d]));
        for (int f = 0; f < 6; ++f) faces[faceKey(hex.nodes[e], f)].push_back({static_cast<Index>(k), f});
    }
    // Neighbour across each face and the face it shares there (-1: none in the part).
    std::vector<std::array<std::pair<Index, int>, 6>> across(n);
    for (std::size_t k = 0; k < n; ++k)
        for (int f = 0; f < 6; ++f) {
            across[k][f] = {static_cast<Index>(k), -1};
            for (const auto& [other, other_face] : faces.at(faceKey(hex.nodes[part.begin + k], f)))
                if (other != k) across[k][f] = {other, other_face};
        }
    std::vector<std::uint8_t> axes(n, kNoThicknessAxis);
    for (std::size_t k = 0; k < n; ++k) {
        std::array<double, 3> run{};
        for (int d = 0; d < 3; ++d) {
            run[d] = extent[k][d];
            for (int side = 0; side < 2; ++side) {
                Index at = static_cast<Index>(k);
                int leave = kAxisFaces[d][side];
                for (std::size_t step = 0; step < n; ++step) {
                    const auto [next, entered] = across[at][leave];
                    if (entered < 0) break;
                    const int axis = axisOfFace(entered);
                    run[d] += extent[next][axis];
                    // Leave the neighbour through the face opposite the one entered.
                    leave = kAxisFaces[axis][kAxisFaces[axis][0] == entered ? 1 : 0];
                    at = next;
                }
            }
        }
        const int thin = static_cast<int>(std::min_element(run.begin(), run.end()) - run.begin());
        const double next_shortest = std::min(run[(thin + 1) % 3], run[(thin + 2) % 3]);
        if (3.0 * run[thin] <= next_shortest) axes[k] = static_cast<std::uint8_t>(thin);
    }
    return axes;
}

}  // namespace rubble::fem

// *CONSTRAINED_BEAM_IN_SOLID (physics.md §4.4, CDIR = 0): host search (binned bounding boxes, then
// Newton inversion of the trilinear map), the one-off mass and momentum transfer N_I m to the host
// nodes, the per-step force transfer N_k f into the host's slots (fixed order), the kinematic
// follow-up x = sum N_I x_I, v = sum N_I v_I, and the release of ties whose host has eroded.
#include "rubble/engine/fem/beam_in_solid.hpp"

#include "rubble/engine/fem/fe_mesh.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace rubble::fem {

std::array<double, 8> hexShapeFunctions(const Vec3& xi) {
    std::array<double, 8> n{};
    for (int i = 0; i < 8; ++i)
        n[i] = 0.125 * (1.0 + kSign[0][i] * xi.x()) * (1.0 + kSign[1][i] * xi.y()) * (1.0 + kSign[2][i] * xi.z());
    return n;
}

std::optional<Vec3> hexNaturalCoordinates(const std::array<Vec3, 8>& corners, const Vec3& point_in, double tolerance) {
    // Relative to the centroid, so the round-off of the residual scales with the element, not with
    // its distance from the origin (an element 6 m out, 0.1 m wide, otherwise stalls at 3e-14 in xi).
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& c : corners) centroid += 0.125 * c;
    std::array<Vec3, 8> x;
    for (int i = 0; i < 8; ++i) x[i] = corners[i] - centroid;
    const Vec3 point = point_in - centroid;
    Vec3 xi = Vec3::Zero();
    bool converged = false;
    for (int it = 0; it < 50 && !converged; ++it) {
        const auto n = hexShapeFunctions(xi);
        Vec3 r = -point;
        Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();
        for (int i = 0; i < 8; ++i) {
            r += n[i] * x[i];
            const double s[3] = {kSign[0][i], kSign[1][i], kSign[2][i]};
            const double f[3] = {1.0 + s[0] * xi.x(), 1.0 + s[1] * xi.y(), 1.0 + s[2] * xi.z()};
            // dN_i / dxi_j = s_j / 8 prod_{k != j} f_k
            jac.col(0) += (0.125 * s[0] * f[1] * f[2]) * x[i];
            jac.col(1) += (0.125 * s[1] * f[0] * f[2]) * x[i];
            jac.col(2) += (0.125 * s[2] * f[0] * f[1]) * x[i];
        }
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(jac);
        if (!lu.isInvertible()) return std::nullopt;
        const Vec3 step = lu.solve(r);
        xi -= step;
        if (!(xi.cwiseAbs().maxCoeff() < 10.0)) return std::nullopt;  // far outside (or NaN)
        converged = step.cwiseAbs().maxCoeff() < 1e-13;
    }
    if (!converged || xi.cwiseAbs().maxCoeff() > 1.0 + tolerance) return std::nullopt;
    return Vec3(xi.cwiseMax(-1.0).cwiseMin(1.0));
}

namespace {

std::array<Vec3, 8> corners(const FeMesh& mesh, Index e) {
    std::array<Vec3, 8> x;
    for (int i = 0; i < 8; ++i) x[i] = mesh.nodes.x[mesh.hexahedra.nodes[e][i]];
    return x;
}

/// Candidate hosts per bin of a uniform grid over the elements' bounding boxes.
class HostBins {
public:
    HostBins(const FeMesh& mesh, const std::vector<Index>& elements) {
        double size = 0.0;
        std::vector<std::pair<Vec3, Vec3>> boxes;
        for (Index e : elements) {
            Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
            for (const Vec3& p : corners(mesh, e)) {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
            const Vec3 pad = Vec3::Constant(1e-6 * (hi - lo).maxCoeff());
            boxes.emplace_back(lo - pad, hi + pad);
            size += (hi - lo).maxCoeff();
        }
        cell_ = elements.empty() ? 1.0 : size / static_cast<double>(elements.size());
        for (std::size_t k = 0; k < elements.size(); ++k) {
            const Key lo = key(boxes[k].first), hi = key(boxes[k].second);
            for (auto i = std::get<0>(lo); i <= std::get<0>(hi); ++i)
                for (auto j = std::get<1>(lo); j <= std::get<1>(hi); ++j)
                    for (auto l = std::get<2>(lo); l <= std::get<2>(hi); ++l)
                        entries_.push_back({Key{i, j, l}, elements[k]});
        }
        std::sort(entries_.begin(), entries_.end());
    }
    /// The elements whose box may contain p, increasing.
    std::vector<Index> candidates(const Vec3& p) const {
        const Key k = key(p);
        auto lo = std::lower_bound(entries_.begin(), entries_.end(), std::pair<Key, Index>{k, 0});
        std::vector<Index> out;
        for (; lo != entries_.end() && lo->first == k; ++lo) out.push_back(lo->second);
        return out;
    }

private:
    using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
    Key key(const Vec3& p) const {
        return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
                static_cast<std::int64_t>(std::floor(p.z() / cell_))};
    }
    double cell_ = 1.0;
    std::vector<std::pair<Key, Index>> entries_;
};

std::string position(const Vec3& p) {
    std::ostringstream s;
    s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return s.str();
}

}  // namespace

std::size_t tieBeamsInSolids(FeMesh& mesh, std::span<const Index> beam_parts, std::span<const Index> solid_parts) {
    const Beams& beams = mesh.beams;
    const Hexahedra& hex = mesh.hexahedra;
    FeNodes& nodes = mesh.nodes;
    std::string solid_names;
    for (Index p : solid_parts) {
        if (p >= mesh.solid_parts.size())
            throw std::invalid_argument("beam in solid: solid part " + std::to_string(p) + " does not exist (" +
                                        std::to_string(mesh.solid_parts.size()) + " parts)");
        solid_names += (solid_names.empty() ? "'" : ", '") + mesh.solid_parts[p].name + "'";
    }
    // The beam nodes to tie, increasing.
    std::vector<std::uint8_t> wanted(nodes.size(), 0);
    for (Index p : beam_parts) {
        if (p >= beams.parts.size())
            throw std::invalid_argument("beam in solid: beam part " + std::to_string(p) + " does not exist (" +
                                        std::to_string(beams.parts.size()) + " parts)");
        for (Index b = beams.parts[p].begin; b < beams.parts[p].end; ++b)
            for (Index n : beams.nodes[b]) wanted[n] = 1;
    }
    std::vector<std::uint8_t> in_solid(nodes.size(), 0);
    for (const auto& e : hex.nodes)
        for (Index n : e) in_solid[n] = 1;
    for (Index n : mesh.beams.ties.node) in_solid[n] = 2;
    std::vector<Index> hosts_allowed;
    for (Index p : solid_parts)
        for (Index e = mesh.solid_parts[p].begin; e < mesh.solid_parts[p].end; ++e)
            if (hex.alive[e]) hosts_allowed.push_back(e);
    std::sort(hosts_allowed.begin(), hosts_allowed.end());
    const HostBins bins(mesh, hosts_allowed);
    struct Found {
        Index node, host;
        Vec3 xi;
    };
    std::vector<Found> found;
    for (Index n = 0; n < nodes.size(); ++n) {
        if (!wanted[n]) continue;
        const std::string which = "beam in solid: beam node " + std::to_string(n) + " at " + position(nodes.x[n]);
        if (in_solid[n] == 1) throw std::invalid_argument(which + " is a node of a hexahedron; it cannot be tied into one");
        if (in_solid[n] == 2) throw std::invalid_argument(which + " is tied already");
        if (nodes.prescribed[n])
            throw std::invalid_argument(which + " has prescribed motion; a tied node follows its host instead");
        std::optional<Found> hit;
        for (Index e : bins.candidates(nodes.x[n]))
            if (const auto xi = hexNaturalCoordinates(corners(mesh, e), nodes.x[n])) {
                hit = Found{n, e, *xi};
                break;
            }
        if (!hit)
            throw std::invalid_argument(which + " lies in no alive hexahedron of solid part(s) " + solid_names +
                                        ": extend the solid or shorten the rebar");
        found.push_back(*hit);
    }
    // Everything checked: tie, moving the nodes' mass and momentum to their hosts.
    BeamInSolidTies& ties = mesh.beams.ties;
    for (const Found& f : found) {
        const auto w = hexShapeFunctions(f.xi);
        const auto& conn = hex.nodes[f.host];
        const double m = nodes.mass[f.node];
        const Vec3 v_node = nodes.v[f.node];
        Vec3 x = Vec3::Zero(), v = Vec3::Zero();
        for (int i = 0; i < 8; ++i) {
            const Index h = conn[i];
            const double share = w[i] * m;
            if (share > 0.0) {
                const double total = nodes.mass[h] + share;
                nodes.v[h] = (nodes.mass[h] * nodes.v[h] + share * v_node) / total;
                nodes.mass[h] = total;
            }
        }
        for (int i = 0; i < 8; ++i) {
            x += w[i] * nodes.x[conn[i]];
            v += w[i] * nodes.v[conn[i]];
        }
        nodes.x[f.node] = x;
        nodes.v[f.node] = v;
        nodes.mass[f.node] = 0.0;
        ties.node.push_back(f.node);
        ties.host.push_back(f.host);
        ties.xi.push_back(f.xi);
        ties.weight.push_back(w);
        ties.mass.push_back(m);
        ties.active.push_back(1);
    }
    return found.size();
}

double releaseTie(FeMesh& mesh, Index t) {
    BeamInSolidTies& ties = mesh.beams.ties;
    if (!ties.active[t]) return 0.0;
    FeNodes& nodes = mesh.nodes;
    const auto& conn = mesh.hexahedra.nodes[ties.host[t]];
    const auto& w = ties.weight[t];
    const double m = ties.mass[t];
    double before = 0.0, after = 0.0;
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
    for (int i = 0; i < 8; ++i) {
        const Index h = conn[i];
        const double v2 = nodes.v[h].squaredNorm();
        before += 0.5 * nodes.mass[h] * v2;
        nodes.mass[h] = std::max(0.0, nodes.mass[h] - w[i] * m);
        after += 0.5 * nodes.mass[h] * v2;
        x += w[i] * nodes.x[h];
        v += w[i] * nodes.v[h];
    }
    const Index n = ties.node[t];
    nodes.x[n] = x;
    nodes.v[n] = v;
    nodes.mass[n] = m;
    after += 0.5 * m * v.squaredNorm();
    ties.active[t] = 0;
    return before - after;
}

double releaseTiesOfErodedHosts(FeMesh& mesh) {
    double energy = 0.0;
    const BeamInSolidTies& ties = mesh.beams.ties;
    for (Index t = 0; t < ties.size(); ++t)
        if (ties.active[t] && !mesh.hexahedra.alive[ties.host[t]]) energy += releaseTie(mesh, t);
    return energy;
}

std::vector<Index> tieHostGroups(const BeamInSolidTies& ties) {
    std::vector<Index> hosts(ties.host.begin(), ties.host.end());
    std::sort(hosts.begin(), hosts.end());
    hosts.erase(std::unique(hosts.begin(), hosts.end()), hosts.end());
    return hosts;
}

TieTransferPlan buildTieTransferPlan(const FeMesh& mesh) {
    const BeamInSolidTies& ties = mesh.beams.ties;
    const Beams& beams = mesh.beams;
    TieTransferPlan plan;
    plan.tie_slot_offset = 8 * mesh.hexahedra.size() + 2 * beams.size();
    // Entries: the ties by host group, each group's ties in tie order.
    const std::vector<Index> hosts = tieHostGroups(ties);
    plan.group_begin.assign(hosts.size() + 1, 0);
    std::vector<Index> group_of(ties.size());
    for (Index t = 0; t < ties.size(); ++t) {
        group_of[t] = static_cast<Index>(std::lower_bound(hosts.begin(), hosts.end(), ties.host[t]) - hosts.begin());
        ++plan.group_begin[group_of[t] + 1];
    }
    for (std::size_t g = 0; g < hosts.size(); ++g) plan.group_begin[g + 1] += plan.group_begin[g];
    plan.tie.resize(ties.size());
    std::vector<Index> next(plan.group_begin.begin(), plan.group_begin.end() - 1);
    for (Index t = 0; t < ties.size(); ++t) plan.tie[next[group_of[t]]++] = t;
    plan.weight.resize(ties.size());
    for (std::size_t i = 0; i < ties.size(); ++i) plan.weight[i] = ties.weight[plan.tie[i]];
    // Each entry's beam slots: the slots of its tied node, in slot order.
    constexpr Index kNone = std::numeric_limits<Index>::max();
    std::vector<Index> entry_of(mesh.nodes.size(), kNone);
    for (Index i = 0; i < ties.size(); ++i) entry_of[ties.node[plan.tie[i]]] = i;
    plan.slot_begin.assign(ties.size() + 1, 0);
    for (const auto& e : beams.nodes)
        for (Index n : e)
            if (entry_of[n] != kNone) ++plan.slot_begin[entry_of[n] + 1];
    for (std::size_t i = 0; i < ties.size(); ++i) plan.slot_begin[i + 1] += plan.slot_begin[i];
    plan.slot.resize(plan.slot_begin.back());
    std::vector<Index> cursor(plan.slot_begin.begin(), plan.slot_begin.end() - 1);
    const std::size_t offset = 8 * mesh.hexahedra.size();
    for (std::size_t b = 0; b < beams.size(); ++b)
        for (int k = 0; k < 2; ++k)
            if (const Index i = entry_of[beams.nodes[b][k]]; i != kNone)
                plan.slot[cursor[i]++] = static_cast<Index>(offset + 2 * b + k);
    return plan;
}

void transferTiedForces(const FeMesh& mesh, const TieTransferPlan& plan, std::span<Vec3> slot_force) {
    const BeamInSolidTies& ties = mesh.beams.ties;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, plan.groups(), 512), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t g = r.begin(); g != r.end(); ++g) {
            std::array<Vec3, 8> host_force;
            for (Vec3& f : host_force) f.setZero();
            for (Index i = plan.group_begin[g]; i != plan.group_begin[g + 1]; ++i) {
                if (!ties.active[plan.tie[i]]) continue;
                Vec3 f = Vec3::Zero();
                for (Index s = plan.slot_begin[i]; s != plan.slot_begin[i + 1]; ++s) f += slot_force[plan.slot[s]];
                for (int k = 0; k < 8; ++k) host_force[k] += plan.weight[i][k] * f;
            }
            std::copy(host_force.begin(), host_force.end(), slot_force.begin() + plan.tie_slot_offset + 8 * g);
        }
    });
}

void followHosts(FeMesh& mesh, const TieTransferPlan& plan) {
    const BeamInSolidTies& ties = mesh.beams.ties;
    FeNodes& nodes = mesh.nodes;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, plan.groups(), 512), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t g = r.begin(); g != r.end(); ++g) {
            const Index first = plan.group_begin[g], end = plan.group_begin[g + 1];
            const auto& conn = mesh.hexahedra.nodes[ties.host[plan.tie[first]]];
            std::array<Vec3, 8> hx, hv;
            for (int k = 0; k < 8; ++k) {
                hx[k] = nodes.x[conn[k]];
                hv[k] = nodes.v[conn[k]];
            }
            for (Index i = first; i != end; ++i) {
                const Index t = plan.tie[i];
                if (!ties.active[t]) continue;
                Vec3 x = Vec3::Zero(), v = Vec3::Zero();
                for (int k = 0; k < 8; ++k) {
                    x += plan.weight[i][k] * hx[k];
                    v += plan.weight[i][k] * hv[k];
                }
                nodes.x[ties.node[t]] = x;
                nodes.v[ties.node[t]] = v;
            }
        }
    });
}

}  // namespace rubble::fem

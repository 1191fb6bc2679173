// MeshSurfaceSearch: rasterising the surface pieces into the face grid, full refreshes of the
// particles' candidates (history carried by particle id and piece), incremental updates after
// erosion, and the node gather plan of the reactions.
#include "rubble/engine/coupling/mesh_surface_search.hpp"

#include "rubble/engine/coupling/piece_geometry.hpp"
#include "rubble/engine/scene.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>

namespace rubble::coupling {

namespace {

double largestRadius(const Particles& p) { return p.size() ? *std::max_element(p.r.begin(), p.r.end()) : 0.0; }

/// The voxel: the mean edge of the exterior faces (or the mean segment), at least twice the reach.
double voxelSize(const Scene& scene, double reach) {
    const FeMesh& mesh = scene.mesh;
    const auto& x = mesh.nodes.x;
    double sum = 0.0;
    std::size_t edges = 0;
    for (fem::FaceId f : mesh.exterior.faces()) {
        const auto q = mesh.exterior.faceNodes(f);
        for (int k = 0; k < 4; ++k) sum += (x[q[(k + 1) % 4]] - x[q[k]]).norm();
        edges += 4;
    }
    if (edges == 0)
        for (const auto& b : mesh.beams.nodes) {
            sum += (x[b[1]] - x[b[0]]).norm();
            ++edges;
        }
    const double mean = edges ? sum / static_cast<double>(edges) : 0.0;
    return std::max(mean, 2.0 * reach);
}

/// Node -> elements CSR of a connectivity list (hexahedra or beams).
template <class Connectivity>
NodeAdjacency nodeAdjacency(std::size_t nodes, const std::vector<Connectivity>& elements) {
    NodeAdjacency a;
    a.begin.assign(nodes + 1, 0);
    for (const auto& e : elements)
        for (Index n : e) ++a.begin[n + 1];
    for (std::size_t n = 0; n < nodes; ++n) a.begin[n + 1] += a.begin[n];
    a.item.resize(a.begin[nodes]);
    std::vector<Index> next(a.begin.begin(), a.begin.end() - 1);
    for (Index e = 0; e < elements.size(); ++e)
        for (Index n : elements[e]) a.item[next[n]++] = e;
    return a;
}

/// History of one contact, keyed by (particle id, piece).
struct SavedContact {
    Index particle;
    PieceId piece;
    double kn, mass, offset;
    Vec3 shear;
    float normal_damping;
    Eigen::Vector3f tangential_damping;
    bool operator<(const SavedContact& o) const { return particle != o.particle ? particle < o.particle : piece < o.piece; }
};

/// A candidate list under construction: rows by particle slot, then copied into MeshContacts.
struct Candidate {
    Index slot;
    PieceId piece;
    bool operator<(const Candidate& o) const { return slot != o.slot ? slot < o.slot : piece < o.piece; }
};

std::vector<SavedContact> saveHistory(const MeshContacts& mc) {
    std::vector<SavedContact> saved;
    const bool friction = !mc.shear.empty();
    for (std::size_t k = 0; k < mc.size(); ++k) {
        if (!carriesHistory(mc.shear, mc.dashpots, k) && mc.kn[k] == 0.0) continue;
        saved.push_back({mc.particle_id[k], mc.piece[k], mc.kn[k], mc.mass[k], mc.offset[k], friction ? mc.shear[k] : Vec3::Zero(),
                         mc.dashpots.normal[k], friction ? Eigen::Vector3f(mc.dashpots.tangential[k].cast<float>()) : Eigen::Vector3f::Zero()});
    }
    std::sort(saved.begin(), saved.end());
    return saved;
}

/// Fills `mc` with the candidates (sorted), taking each one's history from `saved` when it has one.
void assemble(const Particles& p, const std::vector<Candidate>& cands, const std::vector<SavedContact>& saved, MeshContacts& mc) {
    const std::size_t n = p.size(), c = cands.size();
    const bool friction = p.rotating();
    mc.row.assign(n + 1, 0);
    for (const Candidate& k : cands) ++mc.row[k.slot + 1];
    mc.owners.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (mc.row[i + 1] > 0) mc.owners.push_back(static_cast<Index>(i));
        mc.row[i + 1] += mc.row[i];
    }
    mc.piece.resize(c);
    mc.particle_id.resize(c);
    mc.kn.assign(c, 0.0);
    mc.mass.assign(c, 0.0);
    mc.offset.assign(c, 0.0);
    mc.dashpots.normal.assign(c, 0.0f);
    for (auto* v : {&mc.shear.x, &mc.shear.y, &mc.shear.z}) v->assign(friction ? c : 0, 0.0);
    for (auto* v : {&mc.dashpots.tangential.x, &mc.dashpots.tangential.y, &mc.dashpots.tangential.z}) v->assign(friction ? c : 0, 0.0f);
    mc.slot_force.assign(kPieceNodes * c, Vec3::Zero());
    for (std::size_t k = 0; k < c; ++k) {
        mc.piece[k] = cands[k].piece;
        mc.particle_id[k] = p.id[cands[k].slot];
        const SavedContact key{mc.particle_id[k], mc.piece[k], 0, 0, 0, Vec3::Zero(), 0.0f, Eigen::Vector3f::Zero()};
        const auto it = std::lower_bound(saved.begin(), saved.end(), key);
        if (it == saved.end() || it->particle != key.particle || it->piece != key.piece) continue;
        mc.kn[k] = it->kn;
        mc.mass[k] = it->mass;
        mc.offset[k] = it->offset;
        mc.dashpots.normal[k] = it->normal_damping;
        if (friction) {
            mc.shear.set(k, it->shear);
            mc.dashpots.tangential.set(k, it->tangential_damping.cast<double>());
        }
    }
}

}  // namespace

MeshSurfaceSearch::MeshSurfaceSearch(const Scene& scene)
    : skin_(scene.skin()),
      node_skin_(scene.coupling.node_skin > 0.0 ? scene.coupling.node_skin : 4.0 * scene.skin()),
      margin_(0.5 * (skin_ + node_skin_)),
      reach_(largestRadius(scene.particles) + margin_),
      grid_(voxelSize(scene, reach_)) {
    const FeMesh& mesh = scene.mesh;
    node_tie_.assign(mesh.nodes.size(), -1);
    const BeamInSolidTies& ties = mesh.beams.ties;
    for (Index t = 0; t < ties.size(); ++t) node_tie_[ties.node[t]] = static_cast<std::int32_t>(t);
    node_elements_ = nodeAdjacency(mesh.nodes.size(), mesh.hexahedra.nodes);
    node_beams_ = nodeAdjacency(mesh.nodes.size(), mesh.beams.nodes);
    rasterise(scene);
}

bool MeshSurfaceSearch::segmentExposed(const Scene& scene, Index beam) const {
    const FeMesh& mesh = scene.mesh;
    if (!scene.coupling.rebar || !mesh.beams.alive[beam]) return false;
    for (Index n : mesh.beams.nodes[beam]) {
        const std::int32_t t = node_tie_[n];
        if (t >= 0 && mesh.beams.ties.active[static_cast<std::size_t>(t)]) return false;  // still inside its concrete
    }
    return true;
}

std::pair<Vec3, Vec3> MeshSurfaceSearch::pieceBox(const Scene& scene, PieceId piece) const {
    const FeMesh& mesh = scene.mesh;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double inflate = reach_;
    const auto cover = [&](Index n) {
        lo = lo.cwiseMin(node_build_[n]);
        hi = hi.cwiseMax(node_build_[n]);
    };
    if (isSegment(piece)) {
        const Index b = segmentBeam(piece);
        for (Index n : mesh.beams.nodes[b]) cover(n);
        inflate += 0.5 * mesh.beams.diameter[b];
    } else {
        for (Index n : mesh.exterior.faceNodes(piece)) cover(n);
    }
    return {lo - Vec3::Constant(inflate), hi + Vec3::Constant(inflate)};
}

void MeshSurfaceSearch::insertPiece(const Scene& scene, PieceId piece, FaceGrid& grid) const {
    const auto [lo, hi] = pieceBox(scene, piece);
    grid.insert(piece, lo, hi);
}

void MeshSurfaceSearch::enter(const Scene& scene, PieceId piece) {
    insertPiece(scene, piece, grid_);
    const auto watch = [&](Index n) {
        if (watched_[n]) return;
        watched_[n] = 1;
        surface_nodes_.push_back(n);
        // A node that moved more than half the skin since the rasterisation (an interior node the
        // erosion just exposed) makes the piece's box stale: the next step regrids.
        if ((scene.mesh.nodes.x[n] - node_build_[n]).squaredNorm() > 0.25 * node_skin_ * node_skin_) regrid_due_ = true;
    };
    if (isSegment(piece)) {
        exposed_[segmentBeam(piece)] = 1;
        for (Index n : scene.mesh.beams.nodes[segmentBeam(piece)]) watch(n);
    } else {
        for (Index n : scene.mesh.exterior.faceNodes(piece)) watch(n);
    }
}

double MeshSurfaceSearch::nodeDisplacement2(const Scene& scene) const {
    const auto& x = scene.mesh.nodes.x;
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, surface_nodes_.size(), 4096), 0.0,
        [&](const tbb::blocked_range<std::size_t>& r, double m) {
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                const Index n = surface_nodes_[k];
                m = std::max(m, (x[n] - node_build_[n]).squaredNorm());
            }
            return m;
        },
        [](double a, double b) { return std::max(a, b); });
}

std::vector<PieceId> MeshSurfaceSearch::surfacePieces(const Scene& scene) const {
    std::vector<PieceId> out;
    for (fem::FaceId f : scene.mesh.exterior.sorted()) out.push_back(f);
    for (Index b = 0; b < scene.mesh.beams.size(); ++b)
        if (segmentExposed(scene, b)) out.push_back(kSegmentBase + b);
    return out;
}

void MeshSurfaceSearch::rasterise(const Scene& scene) {
    node_build_ = scene.mesh.nodes.x;
    grid_.clear();
    exposed_.assign(scene.mesh.beams.size(), 0);
    watched_.assign(scene.mesh.nodes.size(), 0);
    surface_nodes_.clear();
    regrid_due_ = false;
    for (PieceId piece : surfacePieces(scene)) enter(scene, piece);
    ++regrids_;
}

bool MeshSurfaceSearch::withinReach(const Scene& scene, Index slot, PieceId piece) const {
    const FeMesh& mesh = scene.mesh;
    const Vec3& x = scene.particles.x_build[slot];
    PieceProximity g;
    if (isSegment(piece)) {
        const Index b = segmentBeam(piece);
        g = segmentProximity(mesh.beams.nodes[b][0], mesh.beams.nodes[b][1], 0.5 * mesh.beams.diameter[b], node_build_, x);
    } else {
        g = faceProximity(mesh.exterior.faceNodes(piece), node_build_, x);
    }
    return g.distance < scene.particles.r[slot] + margin_;
}

bool MeshSurfaceSearch::refreshDue(const Scene& scene) const {
    return scene.rebuilds != rebuilds_seen_ || regrid_due_ || nodeDisplacement2(scene) > 0.25 * node_skin_ * node_skin_;
}

void MeshSurfaceSearch::refresh(const Scene& scene, MeshContacts& contacts) {
    // The grid first: rasterised again after a stale entry or when much of the surface moved, else
    // just the pieces whose nodes moved re-placed.
    std::vector<PieceId> moved;
    if (regrid_due_ || !takeMovedNodes(scene, moved)) {
        rasterise(scene);
    } else {
        for (PieceId piece : moved) {
            grid_.remove(piece);
            enter(scene, piece);
        }
    }
    const std::vector<SavedContact> saved = saveHistory(contacts);
    const Particles& p = scene.particles;
    std::vector<Index> row;
    std::vector<PieceId> near;
    grid_.gather(p.x_build, row, near);
    std::vector<Candidate> cands;
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = row[i]; k < row[i + 1]; ++k)
            if (withinReach(scene, i, near[k])) cands.push_back({i, near[k]});
    assemble(p, cands, saved, contacts);
    rebuildNodeGather(scene, contacts);
    rebuilds_seen_ = scene.rebuilds;
    particles_indexed_ = false;
    ++refreshes_;
}

void MeshSurfaceSearch::indexParticles(const Scene& scene) {
    const Particles& p = scene.particles;
    particle_voxels_.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) particle_voxels_[i] = {grid_.voxelOf(p.x_build[i]), i};
    tbb::parallel_sort(particle_voxels_.begin(), particle_voxels_.end());
    particles_indexed_ = true;
}

SurfaceChange MeshSurfaceSearch::update(const Scene& scene, const fem::ErosionStep& erosion, MeshContacts& contacts) {
    const FeMesh& mesh = scene.mesh;
    // The step's net change: a face exposed and then eroded within the step never enters.
    std::vector<PieceId> gone(erosion.faces.removed.begin(), erosion.faces.removed.end());
    std::sort(gone.begin(), gone.end());
    std::vector<PieceId> fresh;
    for (fem::FaceId f : erosion.faces.added)
        if (!std::binary_search(gone.begin(), gone.end(), f)) fresh.push_back(f);
    for (Index b = 0; b < mesh.beams.size(); ++b) {
        if (exposed_[b] && !mesh.beams.alive[b]) {
            gone.push_back(kSegmentBase + b);
            exposed_[b] = 0;
        } else if (!exposed_[b] && segmentExposed(scene, b)) {
            fresh.push_back(kSegmentBase + b);
        }
    }
    std::sort(gone.begin(), gone.end());
    return apply(scene, gone, fresh, contacts);
}

SurfaceChange MeshSurfaceSearch::apply(const Scene& scene, const std::vector<PieceId>& gone, const std::vector<PieceId>& fresh,
                                       MeshContacts& contacts) {
    const FeMesh& mesh = scene.mesh;
    SurfaceChange change;
    if (gone.empty() && fresh.empty()) return change;
    for (PieceId piece : gone) grid_.remove(piece);
    for (PieceId piece : fresh) enter(scene, piece);
    change.removed = gone;
    change.added = fresh;

    // The contacts that stay (their history in place), the ones whose piece went for good (their
    // spring energy leaves with it), and the particles within reach of the pieces that entered (a
    // piece re-placed after its nodes moved keeps the history of its contacts that stay in reach).
    const Particles& p = scene.particles;
    std::vector<Candidate> cands;
    cands.reserve(contacts.size());
    std::vector<PieceId> entering(fresh);
    std::sort(entering.begin(), entering.end());
    const double shear_k = scene.contact_table(0, scene.coupling.material).shear_k;
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = contacts.row[i]; k < contacts.row[i + 1]; ++k) {
            const PieceId piece = contacts.piece[k];
            if (!std::binary_search(gone.begin(), gone.end(), piece)) {
                cands.push_back({i, piece});
                continue;
            }
            ++change.contacts_removed;
            if (contacts.kn[k] == 0.0 || std::binary_search(entering.begin(), entering.end(), piece)) continue;
            const PieceProximity g = isSegment(piece)
                                         ? segmentProximity(mesh.beams.nodes[segmentBeam(piece)][0], mesh.beams.nodes[segmentBeam(piece)][1],
                                                            0.5 * mesh.beams.diameter[segmentBeam(piece)], mesh.nodes.x, p.x[i])
                                         : faceProximity(mesh.exterior.faceNodes(piece), mesh.nodes.x, p.x[i]);
            const double delta = std::max(0.0, g.overlap(p.r[i]) - contacts.offset[k]);
            const double shear2 = contacts.shear.empty() ? 0.0 : contacts.shear[k].squaredNorm();
            change.energy += 0.5 * contacts.kn[k] * (delta * delta + shear_k * shear2);
        }
    if (!fresh.empty()) {
        if (!particles_indexed_) indexParticles(scene);
        for (PieceId piece : fresh) {
            const auto [lo_box, hi_box] = pieceBox(scene, piece);
            for (const FaceGrid::Voxel& v : grid_.voxelsOf(lo_box, hi_box)) {
                const auto lo = std::lower_bound(particle_voxels_.begin(), particle_voxels_.end(), std::pair(v, Index{0}));
                for (auto it = lo; it != particle_voxels_.end() && it->first == v; ++it)
                    if (withinReach(scene, it->second, piece)) {
                        cands.push_back({it->second, piece});
                        ++change.contacts_added;
                    }
            }
        }
    }
    std::sort(cands.begin(), cands.end());
    cands.erase(std::unique(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
                    return a.slot == b.slot && a.piece == b.piece;
                }),
                cands.end());
    assemble(p, cands, saveHistory(contacts), contacts);
    rebuildNodeGather(scene, contacts);
    return change;
}

void MeshSurfaceSearch::maintain(const Scene& scene, MeshContacts& contacts) {
    if (scene.rebuilds != rebuilds_seen_ || regrid_due_) refresh(scene, contacts);
    else if (nodeDisplacement2(scene) > 0.25 * node_skin_ * node_skin_) followNodes(scene, contacts);
}

bool MeshSurfaceSearch::takeMovedNodes(const Scene& scene, std::vector<PieceId>& pieces) {
    pieces.clear();
    const auto& x = scene.mesh.nodes.x;
    const double limit = 0.25 * node_skin_ * node_skin_;
    std::vector<Index> moved;
    for (Index n : surface_nodes_)
        if ((x[n] - node_build_[n]).squaredNorm() > limit) moved.push_back(n);
    if (moved.size() > surface_nodes_.size() / 4) return false;  // much of the surface moved
    const FeMesh& mesh = scene.mesh;
    for (Index n : moved) {
        node_build_[n] = x[n];
        for (Index k = node_elements_.begin[n]; k < node_elements_.begin[n + 1]; ++k) {
            const Index e = node_elements_.item[k];
            for (PieceId f = 6 * e; f < 6 * e + 6; ++f)
                if (mesh.exterior.isExterior(f)) pieces.push_back(f);
        }
        for (Index k = node_beams_.begin[n]; k < node_beams_.begin[n + 1]; ++k)
            if (exposed_[node_beams_.item[k]]) pieces.push_back(kSegmentBase + node_beams_.item[k]);
    }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
    return true;
}

void MeshSurfaceSearch::followNodes(const Scene& scene, MeshContacts& contacts) {
    std::vector<PieceId> pieces;
    if (!takeMovedNodes(scene, pieces)) {
        rasterise(scene);
        refresh(scene, contacts);
        return;
    }
    if (pieces.empty()) return;
    apply(scene, pieces, pieces, contacts);
    ++replacements_;
}

void MeshSurfaceSearch::rebuildNodeGather(const Scene& scene, MeshContacts& mc) const {
    const FeMesh& mesh = scene.mesh;
    std::vector<std::pair<Index, Index>> node_slot;  // (node, slot)
    node_slot.reserve(kPieceNodes * mc.size());
    for (Index k = 0; k < mc.size(); ++k) {
        const PieceId piece = mc.piece[k];
        if (isSegment(piece)) {
            const auto& b = mesh.beams.nodes[segmentBeam(piece)];
            for (int l = 0; l < 2; ++l) node_slot.emplace_back(b[l], kPieceNodes * k + l);
        } else {
            const auto q = mesh.exterior.faceNodes(piece);
            for (int l = 0; l < 4; ++l) node_slot.emplace_back(q[l], kPieceNodes * k + l);
        }
    }
    std::sort(node_slot.begin(), node_slot.end());
    mc.nodes.clear();
    mc.node_row.assign(1, 0);
    mc.node_slot.resize(node_slot.size());
    for (std::size_t s = 0; s < node_slot.size(); ++s) {
        if (mc.nodes.empty() || mc.nodes.back() != node_slot[s].first) {
            if (!mc.nodes.empty()) mc.node_row.push_back(static_cast<Index>(s));
            mc.nodes.push_back(node_slot[s].first);
        }
        mc.node_slot[s] = node_slot[s].second;
    }
    mc.node_row.push_back(static_cast<Index>(node_slot.size()));
    if (mc.nodes.empty()) mc.node_row.assign(1, 0);
}

FaceGrid MeshSurfaceSearch::gridFromScratch(const Scene& scene) const {
    FaceGrid grid(grid_.voxelSize());
    for (PieceId piece : surfacePieces(scene)) insertPiece(scene, piece, grid);
    return grid;
}

std::vector<PieceId> MeshSurfaceSearch::pieces() const {
    std::vector<PieceId> out;
    for (const auto& [voxel, ids] : grid_.contents()) out.insert(out.end(), ids.begin(), ids.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::pair<Index, PieceId>> MeshSurfaceSearch::candidatesByBruteForce(const Scene& scene) const {
    const std::vector<PieceId> all = surfacePieces(scene);
    std::vector<std::pair<Index, PieceId>> out;
    for (Index i = 0; i < scene.particles.size(); ++i)
        for (PieceId piece : all)
            if (withinReach(scene, i, piece)) out.emplace_back(i, piece);
    return out;
}

}  // namespace rubble::coupling

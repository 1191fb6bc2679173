// Particle–mesh contact pass: per particle near the mesh (in parallel over fixed blocks of owners),
// the closest point of each candidate piece, the one-contact-per-surface rule (the walls' rule) with
// the history handed to the piece that carries a dropped contact's part of the surface, then the
// DEM contact law with the penalty stiffness of Eq. 22 on the overlap beyond the one the contact met
// its piece with (LS-DYNA IGNORE = 1); the reactions go through fixed node slots.
#include "rubble/engine/coupling/coupling_passes.hpp"

#include "rubble/engine/contact/surface_contact_rule.hpp"
#include "rubble/engine/coupling/piece_geometry.hpp"
#include "rubble/engine/fem/beam_section.hpp"
#include "rubble/engine/fem/fe_timestep.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/engine/scene.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

namespace rubble::coupling {

using namespace rubble::dem;

namespace {

constexpr std::size_t kGrain = 64;  // owners per block: fixed, so sums are thread-count independent

CouplingPassResult join(CouplingPassResult a, const CouplingPassResult& b) {
    a.elastic += b.elastic;
    a.dissipated += b.dissipated;
    if (b.max_overlap_ratio > a.max_overlap_ratio) {
        a.max_overlap_ratio = b.max_overlap_ratio;
        a.worst_particle = b.worst_particle;
        a.worst_piece = b.worst_piece;
    }
    a.touching += b.touching;
    for (std::size_t g = 0; g < kForceGroups; ++g) {
        a.force[g].resultant += b.force[g].resultant;
        a.force[g].normal += b.force[g].normal;
        a.force[g].tangential += b.force[g].tangential;
    }
    return a;
}

/// Bulk modulus of a beam material from E and G (nu = E / 2G - 1).
double beamBulk(const BeamMaterialModel& m) {
    const double e = young(m), g = shear(m);
    return e * g / (3.0 * (3.0 * g - e));
}

}  // namespace

PieceStiffness pieceStiffness(const Scene& scene, PieceId piece) {
    const FeMesh& mesh = scene.mesh;
    const auto& x = mesh.nodes.x;
    const PenaltyParameters& pen = scene.coupling.penalty;
    double node_mass = std::numeric_limits<double>::infinity();
    if (isSegment(piece)) {
        const Index b = segmentBeam(piece);
        const auto& ends = mesh.beams.nodes[b];
        for (Index n : ends) node_mass = std::min(node_mass, mesh.nodes.mass[n]);
        const double d = mesh.beams.diameter[b];
        const double length = (x[ends[1]] - x[ends[0]]).norm();
        const BeamMaterialModel& material = mesh.beams.parts[mesh.beams.part[b]].material;
        return {segmentStiffness(pen, beamBulk(material), 0.25 * M_PI * d * d, length), node_mass,
                fem::beamAxialStep(length, young(material), density(material))};
    }
    const Index e = fem::ExteriorFaces::element(piece);
    const auto q = mesh.exterior.faceNodes(piece);
    for (Index n : q) node_mass = std::min(node_mass, mesh.nodes.mass[n]);
    const double area = 0.5 * (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]).norm();
    fem::NodeValues corners;
    for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) corners[i][n] = x[mesh.hexahedra.nodes[e][n]][i];
    const double volume = fem::hexGradients(corners).volume;
    const SolidPart& part = mesh.solid_parts[mesh.hexahedra.part[e]];
    const double bulk = std::visit([](const auto& m) { return m.bulk(); }, part.material);
    return {solidFaceStiffness(pen, bulk, area, volume), node_mass, fem::hexahedronCriticalStep(mesh, e)};
}

template <bool Friction>
CouplingPassResult meshContactForces(Scene& scene, MeshContacts& mc, double soft_dt, bool measure_energy) {
    Particles& p = scene.particles;
    FeMesh& mesh = scene.mesh;
    const auto& nodes_x = mesh.nodes.x;
    const auto& nodes_v = mesh.nodes.v;
    const double dt = scene.dt;
    const double step_span = std::max(scene.dt, scene.dt_previous);  // bounds the last position update's dt
    const PenaltyParameters& pen = scene.coupling.penalty;
    const std::uint16_t mesh_material = scene.coupling.material;
    const ContactTable& table = scene.contact_table;
    const std::size_t owners = mc.owners.size();

    CouplingPassResult result = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, owners, kGrain), CouplingPassResult{},
        [&](const tbb::blocked_range<std::size_t>& range, CouplingPassResult acc) {
            std::vector<PieceProximity> geo;  // one particle's candidates, reused
            std::vector<SurfaceTouch> touch;
            std::vector<int> kept_by;
            for (std::size_t o = range.begin(); o != range.end(); ++o) {
                const Index i = mc.owners[o];
                const Index k0 = mc.row[i], count = mc.row[i + 1] - k0;
                const Vec3 xi = p.x[i], vi = p.v[i];
                const double ri = p.r[i], mi = p.m[i];
                Vec3 wi = Vec3::Zero();
                if constexpr (Friction) wi = p.w[i];
                geo.resize(count);
                touch.resize(count);
                kept_by.resize(count);
                for (Index c = 0; c < count; ++c) {
                    const PieceId piece = mc.piece[k0 + c];
                    if (isSegment(piece)) {
                        const Index b = segmentBeam(piece);
                        geo[c] = segmentProximity(mesh.beams.nodes[b][0], mesh.beams.nodes[b][1], 0.5 * mesh.beams.diameter[b],
                                                  nodes_x, xi);
                    } else {
                        geo[c] = faceProximity(mesh.exterior.faceNodes(piece), nodes_x, xi);
                    }
                    touch[c] = {geo[c].gap, geo[c].touches(ri), geo[c].on_boundary};
                }
                applySurfaceContactRule(
                    std::span<const SurfaceTouch>(touch), std::span<int>(kept_by),
                    [&](std::size_t a, std::size_t b) {
                        return sharesPoint(geo[a], isSegment(mc.piece[k0 + a]), geo[b], isSegment(mc.piece[k0 + b]));
                    },
                    [&](std::size_t a, std::size_t b) {
                        return smoothlyJoined(geo[a], isSegment(mc.piece[k0 + a]), geo[b], isSegment(mc.piece[k0 + b]));
                    });
                for (Index c = 0; c < count; ++c) {
                    if (kept_by[c] == kKept) continue;
                    const Index from = k0 + c, to = k0 + static_cast<Index>(kept_by[c]);
                    const bool sprung = mc.kn[from] != 0.0;  // touched last step: its spring is set up
                    if (!sprung && !carriesHistory(mc.shear, mc.dashpots, from)) continue;
                    const double pressed = sprung ? std::max(0.0, geo[c].overlap(ri) - mc.offset[from]) : 0.0;
                    const double overlap_to = geo[kept_by[c]].overlap(ri);
                    if (mc.kn[to] == 0.0 && !carriesHistory(mc.shear, mc.dashpots, to)) {
                        handHistoryOver(mc.shear, mc.dashpots, from, to);
                        mc.kn[to] = mc.kn[from];
                        mc.mass[to] = mc.mass[from];
                        // The spring's compression goes over with it, not the new piece's overlap.
                        mc.offset[to] = std::max(0.0, overlap_to - pressed);
                    } else if (mc.kn[to] != 0.0 && pressed > 0.0) {
                        // Both were pushing: the dropped spring's energy k_f d_f^2 / 2 joins the kept one's
                        // (as far as the kept piece's overlap allows).
                        const double held = std::max(0.0, overlap_to - mc.offset[to]);
                        const double merged = std::sqrt(held * held + mc.kn[from] / mc.kn[to] * pressed * pressed);
                        mc.offset[to] = std::max(0.0, overlap_to - merged);
                    }
                }

                Vec3 f = Vec3::Zero(), t = Vec3::Zero();
                const LawOf<double> law = lawOf(table.law(p.material[i], mesh_material));
                for (Index c = 0; c < count; ++c) {
                    const Index k = k0 + c;
                    const PieceProximity& g = geo[c];
                    Vec3* slots = &mc.slot_force[static_cast<std::size_t>(kPieceNodes) * k];
                    const bool touching = touch[c].touching && kept_by[c] == kKept;
                    if (!touching && !mc.dashpots.holdsForce(k)) {  // open, nothing to settle
                        if constexpr (Friction) mc.shear.set(k, Vec3::Zero());
                        mc.kn[k] = 0.0;
                        mc.offset[k] = 0.0;
                        for (int l = 0; l < kPieceNodes; ++l) slots[l].setZero();
                        continue;
                    }
                    Vec3 v_piece = Vec3::Zero();
                    for (int l = 0; l < g.node_count; ++l) v_piece += g.weight[l] * nodes_v[g.nodes[l]];
                    const double overlap = g.overlap(ri);
                    if (touching && mc.kn[k] == 0.0) {  // first touch: the contact's stiffness (Eq. 22 + soft constraint)
                        const PieceStiffness s = pieceStiffness(scene, mc.piece[k]);
                        mc.mass[k] = mi * s.node_mass / (mi + s.node_mass);
                        mc.kn[k] = penaltyStiffness(pen, s.element_side, mc.mass[k], soft_dt);
                        // What the last step's approach cannot have made was there when the piece came.
                        const double approach = std::max(0.0, -(vi - v_piece).dot(g.normal)) * step_span;
                        mc.offset[k] = std::max(0.0, overlap - approach);
                    }
                    const double kn = mc.kn[k], mstar = mc.mass[k];
                    mc.offset[k] = std::min(mc.offset[k], std::max(0.0, overlap));
                    const double delta = overlap - mc.offset[k];
                    const V3<double> nv = v3(g.normal);
                    V3<double> vrel = v3(vi - v_piece);
                    V3<double> shear{}, tangential_damping{};
                    if constexpr (Friction) {
                        vrel = vrel - ri * cross(v3(wi), nv);
                        shear = v3(mc.shear[k]);
                        tangential_damping = v3(mc.dashpots.tangential[k]);
                    }
                    double normal_damping = mc.dashpots.normal[k];
                    // Held at its offset (leaving, or still inside what it met) the contact carries nothing.
                    const bool pressed = touching && delta > 0.0;
                    const ContactForce<double> cf = dem::contactForce<Friction>(law, kn, mstar * kn, delta, pressed, nv, vrel, dt,
                                                                                normal_damping, shear, tangential_damping,
                                                                                acc.dissipated);
                    mc.dashpots.normal[k] = static_cast<float>(normal_damping);
                    const Vec3 fc = toVec3(cf.force);
                    if constexpr (Friction) {
                        mc.shear.set(k, toVec3(shear));
                        mc.dashpots.tangential.set(k, toVec3(tangential_damping));
                        t -= ri * g.normal.cross(toVec3(cf.tangential));
                    }
                    for (int l = 0; l < kPieceNodes; ++l) slots[l] = l < g.node_count ? Vec3(-g.weight[l] * fc) : Vec3::Zero();
                    if (!touching) {
                        mc.kn[k] = 0.0;
                        mc.offset[k] = 0.0;
                        continue;
                    }
                    f += fc;
                    ++acc.touching;
                    if (delta > acc.max_overlap_ratio * ri) {
                        acc.max_overlap_ratio = delta / ri;
                        acc.worst_particle = p.id[i];
                        acc.worst_piece = mc.piece[k];
                    }
                    if (measure_energy) acc.elastic += contactElasticEnergy(kn, delta, cf.kt, shear);
                    const PieceId piece = mc.piece[k];
                    WallForce& rec = acc.force[isSegment(piece) ? kRebarGroup
                                                                : mesh.hexahedra.component[fem::ExteriorFaces::element(piece)]];
                    const double fn = fc.dot(g.normal);
                    rec.resultant -= fc;
                    rec.normal += std::abs(fn);
                    rec.tangential += (fc - fn * g.normal).norm();
                }
                p.f_external[i] += f;
                if constexpr (Friction) p.t_external[i] += t;
            }
            return acc;
        },
        join);

    // The reactions on the nodes, each node's slots in slot order.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mc.nodes.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
            Vec3 sum = Vec3::Zero();
            for (Index s = mc.node_row[k]; s < mc.node_row[k + 1]; ++s) sum += mc.slot_force[mc.node_slot[s]];
            mesh.nodes.f_external[mc.nodes[k]] += sum;
        }
    });
    return result;
}

template CouplingPassResult meshContactForces<false>(Scene&, MeshContacts&, double, bool);
template CouplingPassResult meshContactForces<true>(Scene&, MeshContacts&, double, bool);

}  // namespace rubble::coupling

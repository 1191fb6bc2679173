// Node pass of the explicit FE model (physics.md §4.1): gather of the element-node slot forces
// through the node CSR in a fixed order, the external-force input (coupling), nodal loads, gravity, mass-proportional damping
// (-alpha m v, dynamic relaxation), prescribed velocity components, and the central difference
// v(n+1/2) = v(n-1/2) + a(n) (dt_prev + dt) / 2, x(n+1) = x(n) + v(n+1/2) dt.
#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/beam_in_solid.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

namespace rubble::fem {

void NodePassResult::join(const NodePassResult& o) {
    kinetic += o.kinetic;
    kinetic_rotation += o.kinetic_rotation;
    potential += o.potential;
    external_power_dt += o.external_power_dt;
    boundary_power_dt += o.boundary_power_dt;
    damping_power_dt += o.damping_power_dt;
    input_power_dt += o.input_power_dt;
    if (finite && !o.finite) {
        finite = false;
        nonfinite_node = o.nonfinite_node;
    }
}

NodeSlots buildNodeSlots(const FeMesh& mesh) {
    const std::size_t n = mesh.nodes.size(), h = mesh.hexahedra.size(), b = mesh.beams.size();
    const std::vector<Index> tie_hosts = tieHostGroups(mesh.beams.ties);
    NodeSlots out;
    out.load_offset = 8 * h + 2 * b + 8 * tie_hosts.size();
    out.slots = out.load_offset + mesh.loads.size();
    for (const NodalLoad& l : mesh.loads) out.load_node.push_back(l.node);
    out.begin.assign(n + 1, 0);
    for (const auto& e : mesh.hexahedra.nodes)
        for (Index k : e) ++out.begin[k + 1];
    for (const auto& e : mesh.beams.nodes)
        for (Index k : e) ++out.begin[k + 1];
    for (Index host : tie_hosts)
        for (Index k : mesh.hexahedra.nodes[host]) ++out.begin[k + 1];
    for (Index k : out.load_node) ++out.begin[k + 1];
    for (std::size_t k = 0; k < n; ++k) out.begin[k + 1] += out.begin[k];
    out.slot.resize(out.begin[n]);
    std::vector<Index> cursor(out.begin.begin(), out.begin.end() - 1);
    for (std::size_t e = 0; e < h; ++e)
        for (int k = 0; k < 8; ++k) out.slot[cursor[mesh.hexahedra.nodes[e][k]]++] = static_cast<Index>(8 * e + k);
    for (std::size_t e = 0; e < b; ++e)
        for (int k = 0; k < 2; ++k) out.slot[cursor[mesh.beams.nodes[e][k]]++] = static_cast<Index>(8 * h + 2 * e + k);
    for (std::size_t g = 0; g < tie_hosts.size(); ++g)
        for (int k = 0; k < 8; ++k)
            out.slot[cursor[mesh.hexahedra.nodes[tie_hosts[g]][k]]++] = static_cast<Index>(8 * h + 2 * b + 8 * g + k);
    for (std::size_t l = 0; l < out.load_node.size(); ++l) out.slot[cursor[out.load_node[l]]++] = static_cast<Index>(out.load_offset + l);
    return out;
}

namespace {
constexpr std::size_t kGrain = 2048;
}

NodePassResult nodeUpdate(FeMesh& mesh, const NodeSlots& slots, std::span<Vec3> slot_force, const Vec3& gravity,
                          double time, double dt_prev, double dt, bool measure_energy) {
    FeNodes& nodes = mesh.nodes;
    const std::size_t n = nodes.size();
    // Loads (ramped) go into their own slots, so the gather below sums them with the elements'.
    for (std::size_t l = 0; l < mesh.loads.size(); ++l) {
        const NodalLoad& load = mesh.loads[l];
        const double ramp = load.ramp_time > 0.0 ? std::min(1.0, time / load.ramp_time) : 1.0;
        slot_force[slots.load_offset + l] = ramp * load.force;
    }
    const double dt_mid = 0.5 * (dt_prev + dt);
    const double ramp_time = mesh.settings.velocity_ramp_time;
    const double bc_scale = ramp_time > 0.0 ? std::min(1.0, (time + 0.5 * dt) / ramp_time) : 1.0;  // at n + 1/2
    std::vector<Vec3> load_v_old(mesh.loads.size());
    for (std::size_t k = 0; k < mesh.loads.size(); ++k) load_v_old[k] = nodes.v[mesh.loads[k].node];
    const double alpha = mesh.settings.mass_damping;
    const double damp_minus = 1.0 - 0.5 * alpha * dt_mid, damp_plus = 1.0 / (1.0 + 0.5 * alpha * dt_mid);
    // Kinetic energy at t(n): (1/2) m v(n-1/2) . v(n+1/2), the form the central difference conserves
    // exactly with the strain energy for a linear system (at the first step v(n-1/2) is v(0)).
    const bool first_step = !(dt_prev > 0.0);
    const bool external = !nodes.f_external.empty();
    NodePassResult result = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, n, kGrain), NodePassResult{},
        [&](const tbb::blocked_range<std::size_t>& r, NodePassResult acc) {
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                const double m = nodes.mass[k];
                if (nodes.orphan[k] || !(m > 0.0)) continue;
                // Gather: f = m g + the node's slots, in slot order.
                Vec3 f = m * gravity;
                for (Index s = slots.begin[k]; s != slots.begin[k + 1]; ++s) f += slot_force[slots.slot[s]];
                Vec3 input = Vec3::Zero();
                if (external) {  // then the forces of other engines (the coupling), consumed here
                    input = nodes.f_external[k];
                    f += input;
                    nodes.f_external[k].setZero();
                }
                nodes.f[k] = f;
                const Vec3 v_old = nodes.v[k];
                Vec3 v_new = (damp_minus * v_old + (dt_mid / m) * f) * damp_plus;
                const std::uint8_t fixed = nodes.prescribed[k];
                if (fixed) {
                    for (int i = 0; i < 3; ++i)
                        if (fixed & (1u << i)) v_new[i] = bc_scale * nodes.bc_velocity[k][i];
                    if (dt_mid > 0.0) {
                        // Reaction that imposes the prescribed components, and its work over the step.
                        const Vec3 free_v = (damp_minus * v_old + (dt_mid / m) * f) * damp_plus;
                        const Vec3 reaction = (m / dt_mid) * (v_new - free_v) * (1.0 + 0.5 * alpha * dt_mid);
                        acc.boundary_power_dt += reaction.dot(0.5 * (v_old + v_new)) * dt_mid;
                    }
                }
                nodes.v[k] = v_new;
                if (external) acc.input_power_dt += input.dot(0.5 * (v_old + v_new)) * dt_mid;
                const Vec3 x_old = nodes.x[k];
                nodes.x[k] = x_old + dt * v_new;
                if (alpha > 0.0) {
                    // The damping force -alpha m (v(n-1/2) + v(n+1/2)) / 2 of the implicit update, times the same mean velocity.
                    const Vec3 v_avg = 0.5 * (v_old + v_new);
                    acc.damping_power_dt += alpha * m * v_avg.squaredNorm() * dt_mid;
                }
                if (!std::isfinite(v_new.squaredNorm()) || !std::isfinite(nodes.x[k].squaredNorm())) {
                    if (acc.finite) acc.nonfinite_node = static_cast<Index>(k);
                    acc.finite = false;
                }
                if (measure_energy) {
                    acc.kinetic += 0.5 * m * (first_step ? v_old.squaredNorm() : v_old.dot(v_new));
                    acc.potential -= m * gravity.dot(x_old);
                }
            }
            return acc;
        },
        [](NodePassResult a, const NodePassResult& b) {
            a.join(b);
            return a;
        });
    // Work of F(n) over the interval around t(n): F . (v(n-1/2) + v(n+1/2)) / 2 dt_mid (the discrete
    // work-energy identity of the central difference).
    for (std::size_t k = 0; k < mesh.loads.size(); ++k) {
        const NodalLoad& load = mesh.loads[k];
        const double ramp = load.ramp_time > 0.0 ? std::min(1.0, time / load.ramp_time) : 1.0;
        result.external_power_dt += ramp * load.force.dot(0.5 * (load_v_old[k] + nodes.v[load.node])) * dt_mid;
    }
    return result;
}

}  // namespace rubble::fem

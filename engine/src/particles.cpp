// Particles: append, rotation switch and cell-order permutation of the SoA state.
#include "rubble/engine/particles.hpp"

#include <cmath>

namespace rubble {

void Particles::add(const Vec3& position, const Vec3& velocity, double radius, double density,
                    double bulk_modulus, std::uint16_t material_id) {
    const double mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    x.push_back(position);
    v.push_back(velocity);
    if (rotating()) w.push_back(Vec3::Zero());
    x_build.push_back(position);
    if (hasExternalForces()) f_external.push_back(Vec3::Zero());
    if (hasExternalForces() && rotating()) t_external.push_back(Vec3::Zero());
    if (recordsForces()) {
        f_record.push_back(Vec3::Zero());
        t_record.push_back(Vec3::Zero());
    }
    r.push_back(radius);
    m.push_back(mass);
    inv_inertia.push_back(1.0 / (0.4 * mass * radius * radius));
    constants.push_back({radius, bulk_modulus * radius, 1.0 / mass});
    material.push_back(material_id);
    id.push_back(static_cast<Index>(id.size()));
}

void Particles::enableRotation(bool on) {
    if (on) w.resize(size(), Vec3::Zero());
    else w.clear();
    if (hasExternalForces()) t_external.assign(rotating() ? size() : 0, Vec3::Zero());
}

void Particles::enableExternalForces() {
    f_external.assign(size(), Vec3::Zero());
    t_external.assign(rotating() ? size() : 0, Vec3::Zero());
}

void Particles::enableForceRecord() {
    f_record.assign(size(), Vec3::Zero());
    t_record.assign(size(), Vec3::Zero());
}

namespace {
template <class T>
void permuteArray(std::vector<T>& a, std::span<const Index> order, std::vector<T>& scratch) {
    if (a.empty()) return;
    scratch.resize(a.size());
    for (std::size_t s = 0; s < order.size(); ++s) scratch[s] = a[order[s]];
    a.swap(scratch);
}
}  // namespace

void Particles::permute(std::span<const Index> order) {
    std::vector<Vec3> v3;
    std::vector<double> d;
    permuteArray(x, order, v3);
    permuteArray(v, order, v3);
    permuteArray(w, order, v3);
    permuteArray(x_build, order, v3);
    permuteArray(f_record, order, v3);
    permuteArray(t_record, order, v3);
    permuteArray(r, order, d);
    permuteArray(m, order, d);
    permuteArray(inv_inertia, order, d);
    std::vector<SphereConstants> c;
    permuteArray(constants, order, c);
    std::vector<std::uint16_t> u16;
    permuteArray(material, order, u16);
    std::vector<Index> ids;
    permuteArray(id, order, ids);
}

}  // namespace rubble

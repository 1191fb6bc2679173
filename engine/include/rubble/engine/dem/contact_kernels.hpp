// Linear spring–dashpot normal force with the no-tension clip (PAPER Eq. 13-14), incremental
// tangential spring with dashpot and Coulomb cap rotated into the current tangent plane (Eq. 15),
// and a constant-moment rolling resistance. Shared by particle–particle and particle–wall contacts;
// each term also returns the energy it dissipates in the step (midpoint-consistent with leapfrog).
#pragma once

#include "rubble/engine/types.hpp"

#include <algorithm>
#include <cmath>

namespace rubble::dem {

/// Energy dissipated by one contact in one step, per mechanism.
struct Dissipation {
    double normal = 0.0, tangential = 0.0, friction = 0.0, rolling = 0.0;
    Dissipation& operator+=(const Dissipation& o) {
        normal += o.normal;
        tangential += o.tangential;
        friction += o.friction;
        rolling += o.rolling;
        return *this;
    }
};

/// Normal force for overlap delta and overlap rate ddot (>= 0 when clip_tension). damping_force_prev
/// holds the dashpot force of the last step: the dashpot's work is counted as (f_prev + f) / 2 * ddot
/// * dt, which with leapfrog's half-step velocities is its exact discrete work.
inline double normalForce(double kn, double cn, double delta, double ddot, double dt, bool clip_tension,
                          double& damping_force_prev, Dissipation& diss) {
    // Leapfrog applies F(t_n) over [t_n - dt/2, t_n + dt/2]. When the contact starts or ends inside
    // that interval, the spring and dashpot give the impulse of the part in contact (overlap moving
    // linearly at ddot), so that first touch and separation carry no first-order error.
    const double travel = std::abs(ddot) * dt;
    double elastic = kn * delta;
    double damping = cn * ddot;
    if (delta < travel) {
        const double in_contact = std::min(1.0, 0.5 + delta / travel);
        damping *= in_contact;
        if (delta < 0.5 * travel) elastic = kn * in_contact * in_contact * 0.5 * travel;
    }
    double fn = elastic + damping;
    if (clip_tension && fn < 0.0) {  // a contact never pulls: the dashpot gives up what would be tension
        damping = -elastic;
        fn = 0.0;
    }
    diss.normal += 0.5 * (damping_force_prev + damping) * ddot * dt;
    damping_force_prev = damping;
    return fn;
}

/// Settles the energy of a dashpot force applied in the last step of a contact that has now ended.
inline void closeNormalDashpot(double ddot, double dt, double& damping_force_prev, Dissipation& diss) {
    diss.normal += 0.5 * damping_force_prev * ddot * dt;
    damping_force_prev = 0.0;
}

/// Tangential force from the spring history `shear` (updated in place), the tangential relative
/// velocity vt at the contact point and the Coulomb cap mu * F_n. Energy, exact for leapfrog: the
/// spring telescopes (k_t |shear|^2 / 2 is its stored energy), the dashpot counts
/// -(f_prev + f) / 2 . vt dt like the normal one, and a slip from the trial state to the held one
/// dissipates -k_t / 2 (held + before) . (held - trial).
inline Vec3 tangentialForce(Vec3& shear, Vec3& damping_force_prev, const Vec3& n, const Vec3& vt, double kt, double ct,
                            double cap, double dt, Dissipation& diss) {
    const double len2 = shear.squaredNorm();
    if (len2 > 0.0) {  // rigid rotation of the history into the new tangent plane, length kept
        const double off = shear.dot(n);
        shear -= off * n;
        const double off2 = off * off;
        // sqrt(len2 / (len2 - off2)), by its expansion while the frame turns by less than ~1e-2 rad
        if (off2 < 1e-4 * len2) shear *= 1.0 + 0.5 * off2 / len2;
        else if (len2 > off2) shear *= std::sqrt(len2 / (len2 - off2));
    }
    const Vec3 before = shear;
    shear += vt * dt;
    Vec3 damping = -ct * vt;
    Vec3 f = -kt * shear + damping;
    const double f2 = f.squaredNorm();
    if (f2 > cap * cap) {  // sliding: the force sits on the cap, the spring holds all of it
        f *= cap / std::sqrt(f2);
        const Vec3 held = kt > 0.0 ? Vec3(f / -kt) : Vec3::Zero();
        diss.friction -= 0.5 * kt * (held + before).dot(held - shear);
        shear = held;
        damping.setZero();
    }
    diss.tangential -= 0.5 * (damping_force_prev + damping).dot(vt) * dt;
    damping_force_prev = damping;
    return f;
}

/// Settles the tangential dashpot's last force when a contact has ended.
inline void closeTangentialDashpot(const Vec3& vt, double dt, Vec3& damping_force_prev, Dissipation& diss) {
    diss.tangential -= 0.5 * damping_force_prev.dot(vt) * dt;
    damping_force_prev.setZero();
}

/// Rolling-resistance moment on the first body: -mu_r F_n R* along the relative rolling rate.
inline Vec3 rollingMoment(const Vec3& relative_spin, const Vec3& n, double mu_r, double fn, double reduced_radius,
                          double dt, Dissipation& diss) {
    const Vec3 rolling = relative_spin - relative_spin.dot(n) * n;
    const double rate = rolling.norm();
    if (!(rate > 0.0)) return Vec3::Zero();
    const double moment = mu_r * fn * reduced_radius;
    diss.rolling += moment * rate * dt;
    return rolling * (-moment / rate);
}

/// Elastic energy held by a contact: k_n delta^2 / 2 + k_t |shear|^2 / 2.
inline double contactElasticEnergy(double kn, double delta, double kt, const Vec3& shear) {
    return 0.5 * kn * delta * delta + 0.5 * kt * shear.squaredNorm();
}

}  // namespace rubble::dem

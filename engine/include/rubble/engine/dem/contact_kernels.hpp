// Linear spring–dashpot normal force with the no-tension clip (PAPER Eq. 13-14), incremental
// tangential spring with dashpot and Coulomb cap rotated into the current tangent plane (Eq. 15),
// and a constant-moment rolling resistance. Shared by particle–particle (T = Lane, a contact per
// lane) and particle–wall contacts (T = double); a lane whose contact is open (`touching` false)
// gets zero force, and the dashpot forces it held last step are settled (their work counted).
// Each term also returns the energy it dissipates in the step (exact for leapfrog).
#pragma once

#include "rubble/engine/contact_table.hpp"
#include "rubble/engine/dem/lanes.hpp"

namespace rubble::dem {

/// Energy dissipated by contacts in one step, per mechanism.
template <class T>
struct DissipationOf {
    T normal = T(0.0), tangential = T(0.0), friction = T(0.0), rolling = T(0.0);
    DissipationOf& operator+=(const DissipationOf& o) {
        normal += o.normal;
        tangential += o.tangential;
        friction += o.friction;
        rolling += o.rolling;
        return *this;
    }
};
using Dissipation = DissipationOf<double>;

inline Dissipation laneSum(const DissipationOf<Lane>& d) {
    return {laneSum(d.normal), laneSum(d.tangential), laneSum(d.friction), laneSum(d.rolling)};
}

/// The constants of a contact law, per lane.
template <class T>
struct LawOf {
    T kn_absolute, norm_k, shear_k, cn_factor, ct_factor, friction, rolling_friction;
    MaskOf<T> clip_tension;
};
inline LawOf<double> lawOf(const PairLaw& l) {
    return {l.kn_absolute, l.norm_k, l.shear_k, l.cn_factor, l.ct_factor, l.friction, l.rolling_friction, l.clip_tension};
}

/// Normal force for overlap delta and overlap rate ddot. damping_force_prev holds the dashpot force
/// of the last step: the dashpot's work is counted as (f_prev + f) / 2 * ddot * dt, which with
/// leapfrog's half-step velocities is its exact discrete work.
template <class T, class M>
T normalForce(const T& kn, const T& cn, const T& delta, const T& ddot, double dt, const M& clip_tension,
              const M& touching, T& damping_force_prev, T& dissipated) {
    // Leapfrog applies F(t_n) over [t_n - dt/2, t_n + dt/2]. When the contact starts or ends inside
    // that interval, the spring and dashpot give the impulse of the part in contact (overlap moving
    // linearly at ddot), so that first touch and separation carry no first-order error.
    const T travel = absOf(ddot) * dt;
    const M partial = touching && delta < travel;
    const T in_contact = minOf(T(1.0), T(0.5) + delta / select(partial, travel, T(1.0)));
    T elastic = kn * delta;
    T damping = cn * ddot;
    damping = select(partial, damping * in_contact, damping);
    elastic = select(partial && delta < T(0.5) * travel, kn * in_contact * in_contact * T(0.5) * travel, elastic);
    T fn = elastic + damping;
    const M tension = clip_tension && fn < T(0.0);  // a contact never pulls: the dashpot gives up the tension
    damping = select(tension, -elastic, damping);
    fn = select(tension, T(0.0), fn);
    damping = select(touching, damping, T(0.0));
    dissipated += T(0.5) * (damping_force_prev + damping) * ddot * dt;
    damping_force_prev = damping;
    return select(touching, fn, T(0.0));
}

/// Tangential force from the spring history `shear` (updated in place), the tangential relative
/// velocity vt at the contact point and the Coulomb cap mu * F_n. Energy, exact for leapfrog: the
/// spring telescopes (k_t |shear|^2 / 2 is its stored energy), the dashpot counts
/// -(f_prev + f) / 2 . vt dt like the normal one, and a slip from the trial state to the held one
/// dissipates -k_t / 2 (held + before) . (held - trial).
template <class T, class M>
V3<T> tangentialForce(V3<T>& shear, V3<T>& damping_force_prev, const V3<T>& n, const V3<T>& vt, const T& kt,
                      const T& ct, const T& cap, double dt, const M& touching, DissipationOf<T>& diss) {
    // Rigid rotation of the history into the new tangent plane, its length kept.
    const T len2 = dot(shear, shear);
    const T off = dot(shear, n);
    const T rest2 = len2 - off * off;
    const T keep = select(rest2 > T(0.0), sqrtOf(len2 / select(rest2 > T(0.0), rest2, T(1.0))), T(1.0));
    const V3<T> before = keep * (shear - off * n);
    const V3<T> trial = before + T(dt) * vt;
    const V3<T> viscous = -ct * vt;
    V3<T> f = viscous - kt * trial;
    const T f2 = dot(f, f);
    const M sliding = touching && f2 > cap * cap;  // the force sits on the cap, the spring holds all of it
    f = select(sliding, (cap / sqrtOf(select(sliding, f2, T(1.0)))) * f, f);
    const V3<T> zero{T(0.0), T(0.0), T(0.0)};
    const V3<T> spring_held = select(kt > T(0.0), (T(-1.0) / select(kt > T(0.0), kt, T(1.0))) * f, zero);
    const V3<T> held = select(sliding, spring_held, trial);
    diss.friction += select(sliding, T(-0.5) * kt * dot(held + before, held - trial), T(0.0));
    const V3<T> damping = select(touching && !sliding, viscous, zero);
    diss.tangential -= T(0.5) * dot(damping_force_prev + damping, vt) * dt;
    damping_force_prev = damping;
    shear = select(touching, held, zero);
    return select(touching, f, zero);
}

/// Rolling-resistance moment on the first body: -mu_r F_n R* along the relative rolling rate.
template <class T>
V3<T> rollingMoment(const V3<T>& relative_spin, const V3<T>& n, const T& mu_r, const T& fn, const T& reduced_radius,
                    double dt, T& dissipated) {
    const V3<T> rolling = relative_spin - dot(relative_spin, n) * n;
    const T rate = sqrtOf(dot(rolling, rolling));
    const auto turning = rate > T(0.0);
    const T moment = mu_r * fn * reduced_radius;
    dissipated += select(turning, moment * rate * dt, T(0.0));
    return select(turning, (-moment / select(turning, rate, T(1.0))) * rolling, V3<T>{T(0.0), T(0.0), T(0.0)});
}

/// Elastic energy held by a contact: k_n delta^2 / 2 + k_t |shear|^2 / 2.
template <class T>
T contactElasticEnergy(const T& kn, const T& delta, const T& kt, const V3<T>& shear) {
    return T(0.5) * kn * delta * delta + T(0.5) * kt * dot(shear, shear);
}

/// One contact (or one per lane) of a sphere with a body of effective mass m* (k_n, m* k_n given):
/// normal along n (from the body to the sphere), relative velocity vrel of the sphere's contact point.
template <class T>
struct ContactForce {
    V3<T> force;       ///< on the sphere
    V3<T> tangential;  ///< its tangential part (torque arm n x F_t)
    T fn;              ///< normal magnitude (>= 0 with the no-tension clip)
    T kt;              ///< tangential stiffness (elastic energy)
};

template <bool Friction, class T, class M>
ContactForce<T> contactForce(const LawOf<T>& law, const T& kn, const T& mk, const T& delta, const M& touching,
                             const V3<T>& n, const V3<T>& vrel, double dt, T& damping_force_prev, V3<T>& shear,
                             V3<T>& tangential_damping_prev, DissipationOf<T>& diss) {
    const T root_mk = sqrtOf(mk);
    const T ddot = -dot(vrel, n);
    ContactForce<T> c;
    c.fn = normalForce(kn, law.cn_factor * root_mk, delta, ddot, dt, law.clip_tension, touching, damping_force_prev,
                       diss.normal);
    c.force = c.fn * n;
    c.kt = T(0.0);
    if constexpr (Friction) {
        c.kt = law.shear_k * kn;
        c.tangential = tangentialForce(shear, tangential_damping_prev, n, vrel + ddot * n, c.kt,
                                       law.ct_factor * root_mk, law.friction * maxOf(c.fn, T(0.0)), dt, touching, diss);
        c.force = c.force + c.tangential;
    }
    return c;
}

}  // namespace rubble::dem

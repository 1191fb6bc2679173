// The material's history tensors (materials::historyTensors: the J2 back stress, CSCM's total strain)
// turned with the stress by the increment's rotation q: t <- q t q^T (physics.md §4.1).
#pragma once

#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/materials/solid_material.hpp"

#include <algorithm>
#include <array>
#include <span>

namespace rubble::fem {

template <class Material>
void rotateHistoryTensors(const std::array<std::array<double, 3>, 3>& q, std::span<double> history) {
    for (const std::size_t at : materials::historyTensors<Material>()) {
        materials::SymTensor t;
        std::copy_n(history.begin() + at, 6, t.begin());
        t = rotateSymmetric(q, t);
        std::copy_n(t.begin(), 6, history.begin() + at);
    }
}

}  // namespace rubble::fem

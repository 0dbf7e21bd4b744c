#pragma once
// Small set-ups shared by the tests.

#include "grainlab/engine/world.hpp"

#include <cmath>
#include <numbers>

namespace grainlab::test {

using namespace grainlab::engine;
using math::Vec3;

inline double sphere_mass(double r, double rho) {
    return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

/// A world with one particle material "grain" and one wall material "wall", both using `model`.
inline World make_world(const ContactModel& model, double skin, double density = 2650.0) {
    WorldSettings s;
    s.skin = skin;
    World w(s);
    w.contact_models().add_material("grain", density);
    w.contact_models().add_material("wall", 7800.0);
    w.contact_models().assign("grain", "grain", model);
    w.contact_models().assign("grain", "wall", model);
    return w;
}

inline void use_fixed_step(World& w, double dt) {
    w.settings().timestep.mode = TimestepMode::fixed;
    w.settings().timestep.fixed = dt;
}

} // namespace grainlab::test

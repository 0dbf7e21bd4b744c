#pragma once
// The triaxial test's flexible sleeve of finite elements (docs/membrane.md): its settings and
// scenario keys, and the parked membrane wall a test's world is built with.

#include "grainlab/engine/membrane/membrane.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/io/keys.hpp"
#include "grainlab/prep/container.hpp"

namespace grainlab::lab {

/// How a flexible boundary's pressure is set while it holds the specimen: the cell pressure
/// itself, as in a lab cell, or servo-adjusted so that the soil's normal stress on it is the
/// target (the rule of a PFC–FLAC sleeve held within 1 %, and of the embankment-fill study's
/// particle membrane). Shared by the sleeve and the membrane of bonded spheres.
enum class MembraneControl { pressure, servo };

struct PressureControl {
    MembraneControl control = MembraneControl::servo;
    /// The fraction of the stress error the pressure servo corrects per step.
    double servo_gain = 0.01;
    /// Undrained: the fraction of the volume error the pressure servo corrects per step.
    double volume_gain = 5e-4;

    template <class K, class Self>
    static void keys(K& k, Self& s) {
        using io::Dimension;
        k.choice("control", s.control,
                 io::Choices<MembraneControl>{{"servo", MembraneControl::servo},
                                              {"pressure", MembraneControl::pressure}},
                 "servo: the pressure adjusted so that the soil's stress on the membrane is σ3; "
                 "pressure: the pressure is σ3, as in a lab cell");
        k.number("servo_gain", s.servo_gain, Dimension::none, 1e-5, 0.5, "[1e-5, 0.5]",
                 "the fraction of the stress error the pressure servo corrects per step");
        k.number("volume_gain", s.volume_gain, Dimension::none, 1e-4, 1.0, "[1e-4, 1]",
                 "undrained: the fraction of the volume error the pressure servo corrects per "
                 "step (the pressure for it from the membrane's contact stiffness)");
    }
};

struct SleeveSpec {
    /// A latex-like sleeve: E 1.4 MPa, ν 0.49, 0.5 mm thick, 930 kg/m³; damping 0.5 so that
    /// its light nodes come to rest with the specimen (docs/membrane.md).
    engine::MembraneMaterial material{1.4e6, 0.49, 0.5e-3, 930.0, 0.5};
    double mesh_size = 0.0; ///< target element edge [m]; 0: the particles' mean diameter
    PressureControl pressure;
    /// The nodes' inertial masses raised so that the sleeve never sets the time step
    /// (engine::Membrane::scale_inertia); false: real masses.
    bool scaled_inertia = true;

    template <class K, class Self>
    static void keys(K& k, Self& s) {
        using io::Dimension;
        auto& m = s.material;
        k.number("young", m.young, Dimension::stress, 1e3, 1e12, "[1 kPa, 1e12 Pa]",
                 "the sleeve's Young's modulus E");
        k.number("poisson", m.poisson, Dimension::none, 0.0, 0.499, "[0, 0.499]",
                 "the sleeve's Poisson's ratio ν");
        k.number("thickness", m.thickness, Dimension::length, 1e-6, 1.0, "[1 µm, 1 m]",
                 "the sleeve's thickness t");
        k.number("density", m.density, Dimension::density, 1.0, 1e9, "[1, 1e9] kg/m3",
                 "the sleeve's density (its nodes' lumped masses)");
        k.number("damping", m.damping, Dimension::none, 0.0, 0.99, "[0, 0.99]",
                 "viscous damping, a fraction of critical for a node on its own elements");
        k.boolean("bending", m.bending,
                  "a shell: the plate's bending stiffness E t³ / (12 (1 − ν²)) with rotations "
                  "at the nodes, clamped at the tied rings (Discrete Kirchhoff Triangles); "
                  "false: a pure membrane");
        k.number("mesh_size", s.mesh_size, Dimension::length, 0.0, 10.0, "0 (auto) or (0, 10] m",
                 "target element edge; 0: the particles' mean diameter");
        PressureControl::keys(k, s.pressure);
        k.boolean("scaled_inertia", s.scaled_inertia,
                  "the nodes' inertial masses raised so that the sleeve never sets the time "
                  "step (quasi-static tests); false: its real masses");
    }
};

/// The name of the sleeve's wall in a test's world.
inline constexpr const char* sleeve_wall = "membrane";

/// Adds the sleeve of `container` (a cylinder whose walls `world` holds) as a parked membrane
/// wall of the lateral wall's material, its end rings tied to the platens; MembraneCell places
/// it on the specimen at the end of the consolidation. Throws SetupError for a box.
void add_sleeve(engine::World& world, const prep::Container& container, const SleeveSpec& spec);

} // namespace grainlab::lab

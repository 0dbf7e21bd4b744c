#include "grainlab/prep/generator.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/prep/cell.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <numbers>
#include <numeric>

namespace grainlab::prep {

using namespace engine;

namespace {
constexpr double pi = std::numbers::pi;

double ball_volume(double d) {
    return pi / 6.0 * d * d * d;
}

std::vector<double> kpa(std::vector<double> v) {
    for (double& x : v) x *= 1e-3;
    return v;
}

/// Random sequential insertion of spheres (radii r) without overlap, largest first, in a
/// uniform grid of cells no smaller than the largest diameter.
std::vector<Vec3> insert(const Container& c, const std::vector<double>& r, math::Random& rng) {
    const double cell = 2.0 * r.front();
    const Vec3 lo = c.shape == ContainerShape::cylinder
                        ? Vec3{-0.5 * c.diameter, -0.5 * c.diameter, c.bottom}
                        : Vec3{-0.5 * c.size.x, -0.5 * c.size.y, c.bottom};
    const Vec3 ext = c.shape == ContainerShape::cylinder ? Vec3{c.diameter, c.diameter, c.height}
                                                         : Vec3{c.size.x, c.size.y, c.height};
    const int nx = std::max(1, static_cast<int>(ext.x / cell)),
              ny = std::max(1, static_cast<int>(ext.y / cell)),
              nz = std::max(1, static_cast<int>(ext.z / cell));
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx) * ny * nz);
    auto cell_of = [&](double v, double l, double e, int n) {
        return std::clamp(static_cast<int>((v - l) / e * n), 0, n - 1);
    };
    std::vector<Vec3> pos;
    pos.reserve(r.size());
    constexpr int attempts = 5000;
    for (std::size_t i = 0; i < r.size(); ++i) {
        bool placed = false;
        for (int a = 0; a < attempts && !placed; ++a) {
            const Vec3 x = c.random_point(rng, r[i]);
            const int cx = cell_of(x.x, lo.x, ext.x, nx), cy = cell_of(x.y, lo.y, ext.y, ny),
                      cz = cell_of(x.z, lo.z, ext.z, nz);
            bool free = true;
            for (int k = std::max(0, cz - 1); free && k <= std::min(nz - 1, cz + 1); ++k)
                for (int j = std::max(0, cy - 1); free && j <= std::min(ny - 1, cy + 1); ++j)
                    for (int h = std::max(0, cx - 1); free && h <= std::min(nx - 1, cx + 1); ++h)
                        for (std::uint32_t q :
                             cells[(static_cast<std::size_t>(k) * ny + j) * nx + h]) {
                            const double s = r[i] + r[q];
                            if (math::norm2(pos[q] - x) < s * s) {
                                free = false;
                                break;
                            }
                        }
            if (!free) continue;
            cells[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx].push_back(
                static_cast<std::uint32_t>(i));
            pos.push_back(x);
            placed = true;
        }
        if (!placed)
            throw SetupError(fmt::format(
                "preparation.insert_radius_fraction: could not place particle {} of {} (diameter "
                "{:.4g} mm at insertion) without overlap in {} attempts; the insertion packing is "
                "too dense, accepted range: lower the fraction (0.2–0.5 is typical)",
                i + 1, r.size(), 2e3 * r[i], attempts));
    }
    return pos;
}

/// Runs the stages of one preparation on a World, with progress and equilibrium checks.
class Preparation {
  public:
    Preparation(World& w, Container& c, const ParticleMaterial& m, const PrepSpec& s,
                const Progress& p, double r_min, double r_max)
        : w_(w), c_(c), mat_(m), spec_(s), progress_(p), r_min_(r_min), r_max_(r_max),
          cell_(c, w, s.servo, 0.002 * r_min) {}

    /// Grows all radii by `total` (may be < 1: shrinks) at the spec's rate, cycling.
    void grow(double total, const std::string& stage) {
        const int every = 10;
        // The largest particle's surface moves at most growth_per_step × the smallest radius per
        // step: a large sphere growing faster would hit small ones at high speed.
        const double rate = spec_.growth_per_step * r_min_ / r_max_;
        const double step_factor = std::pow(1.0 + rate, every);
        double done = 1.0;
        while (total > 1.0 ? done < total : done > total) {
            const double f = total > 1.0 ? std::fmin(step_factor, total / done)
                                         : std::fmax(1.0 / step_factor, total / done);
            w_.scale_radii(f);
            done *= f;
            for (int i = 0; i < every; ++i) step();
            if (tick())
                show_progress(fmt::format("{}: radii at {:.1f} % of the way, step {}, {} contacts",
                                          stage, 100.0 * std::log(done) / std::log(total),
                                          w_.step_count(), w_.contact_count()));
        }
    }

    /// Cycles until the unbalanced-force ratio (and, with a servo, every wall's stress error)
    /// is within the criteria; returns false if max_steps ran out first.
    template <class Extra>
    bool settle(const std::string& stage, Extra extra_done, std::uint64_t max_steps = 0,
                double ratio = 0.0) {
        const auto& eq = spec_.equilibrium;
        if (ratio == 0.0) ratio = eq.unbalanced_force_ratio;
        const bool quiet = max_steps > 0; // a bounded relaxation, not an equilibrium stage
        if (max_steps == 0) max_steps = eq.max_steps;
        const std::uint64_t start = w_.step_count();
        while (w_.step_count() - start < max_steps) {
            for (int i = 0; i < eq.check_interval; ++i) step();
            close_stress_window();
            const double ufr = unbalanced_ratio();
            const bool done = ufr <= ratio && extra_done();
            if (tick() || done) {
                const std::string line = fmt::format(
                    "{}: step {}, unbalanced-force ratio {:.2e} (criterion {:.1e}){}", stage,
                    w_.step_count(), ufr, ratio,
                    servo_ ? fmt::format(", wall stresses {:.4g} kPa (error {:.2f} %)",
                                         fmt::join(kpa(stress_means_), "/"), 100.0 * stress_error_)
                           : std::string());
                done ? say(line) : show_progress(line);
            }
            if (done) return true;
        }
        if (quiet) return false;
        report_.warnings.push_back(fmt::format(
            "{}: no equilibrium within preparation.equilibrium.max_steps = {} (unbalanced-force "
            "ratio {:.2e}, criterion {:.1e})",
            stage, eq.max_steps, unbalanced_ratio(), ratio));
        say("warning: " + report_.warnings.back());
        return false;
    }

    double porosity() {
        if (servo_) c_.update_from_walls(w_, cell_.walls());
        return measure::porosity(w_, c_.region()).porosity;
    }

    double unbalanced_ratio() const {
        if (w_.contact_count() == 0) return 0.0; // nothing touches: no force to balance
        return w_.unbalanced_force_ratio();
    }

    /// Particle–particle friction and the stiffness factor of every contact model.
    void set_contacts(double mu, double stiffness_factor) {
        auto scaled = [&](LinearParams p) {
            p.kn *= stiffness_factor, p.ks *= stiffness_factor, p.emod *= stiffness_factor;
            return p;
        };
        LinearParams pp = scaled(mat_.particle_contact);
        pp.friction = mu;
        w_.contact_models().assign(mat_.name, mat_.name, pp);
        w_.contact_models().assign(mat_.name, "wall", scaled(mat_.wall_contact));
        w_.contact_models_changed();
        friction_now_ = mu;
        stiffness_now_ = stiffness_factor;
    }
    void set_friction(double mu) { set_contacts(mu, stiffness_now_); }

    /// Raises the stiffness factor geometrically to 1 over `steps` steps, cycling: normal and
    /// shear forces rise by the same factor everywhere, so the particles stay balanced, and the
    /// slow rise lets the servo unload the walls without overshoot.
    void restore_stiffness(std::uint64_t steps) {
        const int every = 10;
        const double per = std::pow(1.0 / stiffness_now_, every / static_cast<double>(steps));
        while (stiffness_now_ < 1.0) {
            const double next = std::fmin(1.0, stiffness_now_ * per);
            // Normal forces follow the stiffness through the overlaps; the incremental shear
            // forces are scaled with it, so the packing stays balanced.
            w_.scale_shear_history(next / stiffness_now_);
            set_contacts(friction_now_, next);
            for (int i = 0; i < every; ++i) step();
            if (tick())
                show_progress(fmt::format("restoring the test stiffness: {:.3g} of it, step {}",
                                          stiffness_now_, w_.step_count()));
        }
    }

    /// Enables the isotropic servo on every wall of the container.
    void start_servo() { servo_ = true; }
    double stress_error() const { return stress_error_; }
    double friction_now() const { return friction_now_; }
    PrepReport& report() { return report_; }

    void say(const std::string& s) const {
        if (progress_.message) progress_.message(s);
    }
    void show_progress(const std::string& s) const {
        if (progress_.update)
            progress_.update(s);
        else
            say(s);
    }

  private:
    void step() {
        if (progress_.stop && progress_.stop->load(std::memory_order_relaxed))
            throw Interrupted("preparation interrupted");
        if (servo_) control_walls();
        w_.step();
    }

    bool tick() {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::seconds(2)) return false;
        last_ = now;
        return true;
    }

    /// One servo update of every wall from the last forces (docs/triaxial.md).
    void control_walls() {
        const CellStresses s = cell_.servo_all(w_, spec_.stress);
        stress_sum_.resize(s.wall_count(), 0.0);
        for (std::size_t k = 0; k < s.wall_count(); ++k) stress_sum_[k] += s.wall(k);
        ++stress_samples_;
    }

    /// Largest error of the walls' mean stresses since the last call (the check interval).
    void close_stress_window() {
        if (stress_samples_ == 0) return;
        double worst = 0.0;
        stress_means_.clear();
        for (double& sum : stress_sum_) {
            const double mean = sum / static_cast<double>(stress_samples_);
            stress_means_.push_back(mean);
            worst = std::fmax(worst, std::fabs(mean - spec_.stress) / spec_.stress);
            sum = 0.0;
        }
        stress_samples_ = 0;
        stress_error_ = worst;
    }

    World& w_;
    Container& c_;
    const ParticleMaterial& mat_;
    const PrepSpec& spec_;
    const Progress& progress_;
    double r_min_, r_max_; ///< final radii
    bool servo_ = false;
    Cell cell_;
    std::vector<double> stress_sum_;   ///< per wall, over the current check interval
    std::vector<double> stress_means_; ///< per wall, over the last check interval [Pa]
    std::uint64_t stress_samples_ = 0;
    double stress_error_ = 0.0, friction_now_ = 0.0, stiffness_now_ = 1.0;
    PrepReport report_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
} // namespace

std::vector<double> draw_diameters(const Gradation& g, double solid_volume, math::Random& rng) {
    std::vector<double> d;
    double total = 0.0;
    for (std::size_t k = 0; k < g.ranges().size(); ++k) {
        const double target = g.ranges()[k].fraction * solid_volume;
        double filled = 0.0;
        while (filled < target) {
            const double x = g.draw(k, rng);
            // Stop short rather than overshoot by more than half a particle.
            if (filled + 0.5 * ball_volume(x) > target && filled > 0.0) break;
            d.push_back(x);
            filled += ball_volume(x);
        }
        total += filled;
    }
    const double f = std::cbrt(solid_volume / total);
    for (double& x : d) x *= f;
    std::sort(d.begin(), d.end(), std::greater<>());
    return d;
}

namespace {
/// The clumps' geometries, built in parallel in blocks between which progress is told. An error
/// may not leave a parallel loop: the first grain's (in order) is rethrown after it.
std::vector<ClumpGeometry> build_grains(const std::vector<GrainRecipe>& recipes,
                                        const Progress& progress) {
    std::vector<ClumpGeometry> grains(recipes.size());
    const std::size_t block = 512;
    auto last = std::chrono::steady_clock::now();
    std::vector<std::exception_ptr> failed(grains.size());
    for (std::size_t b = 0; b < grains.size(); b += block) {
        const auto end = static_cast<std::ptrdiff_t>(std::min(grains.size(), b + block));
#pragma omp parallel for schedule(dynamic, 4)
        for (auto k = static_cast<std::ptrdiff_t>(b); k < end; ++k) {
            const auto i = static_cast<std::size_t>(k);
            try {
                grains[i] = build_grain(recipes[i]);
            } catch (...) {
                failed[i] = std::current_exception();
            }
        }
        for (auto k = static_cast<std::ptrdiff_t>(b); k < end; ++k)
            if (failed[static_cast<std::size_t>(k)])
                std::rethrow_exception(failed[static_cast<std::size_t>(k)]);
        if (progress.stop && progress.stop->load(std::memory_order_relaxed))
            throw Interrupted("preparation interrupted");
        const auto now = std::chrono::steady_clock::now();
        const bool all = end == static_cast<std::ptrdiff_t>(grains.size());
        const auto& show = all || !progress.update ? progress.message : progress.update;
        if (show && (now - last > std::chrono::seconds(2) || all)) {
            show(fmt::format("clumps: {} of {} grains built", end, grains.size()));
            last = now;
        }
    }
    return grains;
}

/// Where the bodies go: indices largest first (below grains.size(): a clump, else a sphere),
/// their positions, whether a sphere stays, the clumps' orientations.
struct Insertion {
    std::vector<std::size_t> order;
    std::vector<Vec3> at;
    std::vector<char> keep;
    std::vector<Quat> turn;
    std::size_t deleted = 0; ///< spheres that overlapped a clump
};

/// Insertion at the fraction f of the size, largest first: clumps by their bounding spheres
/// `bound`.
Insertion insert_bodies(const Container& vessel, const std::vector<ClumpGeometry>& grains,
                        const std::vector<double>& bound, const std::vector<double>& sphere_r,
                        double f, const ClumpMix& clumps, math::Random& rng) {
    Insertion in;
    std::vector<std::size_t>& order = in.order;
    order.resize(grains.size() + sphere_r.size());
    std::iota(order.begin(), order.end(), 0);
    auto size_of = [&](std::size_t k) {
        return k < grains.size() ? bound[k] : sphere_r[k - grains.size()];
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return size_of(a) > size_of(b); });
    std::vector<Vec3>& at = in.at;
    std::vector<char>& keep = in.keep;
    at.resize(order.size());
    keep.assign(order.size(), 1);
    auto place = [&](const std::vector<std::size_t>& which) {
        std::vector<double> r;
        for (std::size_t k : which) r.push_back(f * size_of(k));
        const std::vector<Vec3> x = insert(vessel, r, rng);
        for (std::size_t i = 0; i < which.size(); ++i) at[which[i]] = x[i];
    };
    std::vector<Quat>& turn = in.turn;
    turn.resize(grains.size());
    if (!clumps.delete_overlapped_spheres) {
        place(order);
    } else { // Wu et al. (2021): each kind on its own, then spheres that overlap a clump go
        std::vector<std::size_t> first, second;
        for (std::size_t k : order) (k < grains.size() ? first : second).push_back(k);
        if (!first.empty()) place(first);
        if (!second.empty()) place(second);
    }
    for (std::size_t k = 0; k < grains.size(); ++k) turn[k] = random_orientation(rng);
    if (clumps.delete_overlapped_spheres)
        for (std::size_t s = grains.size(); s < order.size(); ++s) {
            const double rs = f * sphere_r[s - grains.size()];
            for (std::size_t k = 0; k < grains.size() && keep[s]; ++k) {
                if (math::norm(at[s] - at[k]) >= rs + f * bound[k]) continue;
                for (std::size_t m = 0; m < grains[k].centre.size() && keep[s]; ++m) {
                    const Vec3 c = at[k] + math::rotate(turn[k], f * grains[k].centre[m]);
                    if (math::norm(at[s] - c) < rs + f * grains[k].radius[m]) keep[s] = 0;
                }
            }
            in.deleted += keep[s] ? 0 : 1;
        }

    return in;
}

WorldSettings preparation_settings(const PrepSpec& spec, const Container& vessel, double r_min,
                                   double r_max) {
    WorldSettings ws;
    ws.local_damping = spec.local_damping;
    ws.skin = 0.5 * r_min;             // half the smallest final radius (a pebble's, with clumps)
    ws.timestep.steps_per_contact = 0; // quasi-static: dashpots only dissipate, e need not be exact
    const double reach = 2.0 * vessel.smallest_dimension() + 2.0 * r_max;
    const double half = 0.5 * std::fmax(vessel.diameter, std::fmax(vessel.size.x, vessel.size.y));
    ws.domain = Box{{-half - reach, -half - reach, vessel.bottom - reach},
                    {half + reach, half + reach, vessel.bottom + vessel.height + reach}};
    return ws;
}

/// The expansion method's end: the radii corrected to the target porosity (overlaps and wall
/// caps count), a few times, then equilibrium with the test friction.
bool correct_porosity(Preparation& prep, const PrepSpec& spec, const ParticleMaterial& material,
                      std::uint64_t relax) {
    for (int it = 0; it < 4; ++it) {
        const double n = prep.porosity();
        if (std::fabs(n - spec.porosity) <= 0.001) break;
        prep.say(fmt::format("porosity {:.4f}, target {:.4f}: radii corrected", n, spec.porosity));
        prep.grow(std::cbrt((1.0 - spec.porosity) / (1.0 - n)), "porosity correction");
        prep.settle(
            "relaxation", [] { return true; }, relax);
    }
    prep.set_friction(material.particle_contact.friction);
    return prep.settle("equilibrium with the test friction", [] { return true; });
}

/// The servo method's end: compression to the stress (lowering the friction until the target
/// porosity is reached, when it is the target), then equilibrium with the test's friction and
/// stiffness.
bool compress_by_servo(Preparation& prep, const PrepSpec& spec, const ParticleMaterial& material) {
    prep.start_servo();
    prep.set_contacts(spec.friction, spec.stiffness_factor);
    const double tol = spec.equilibrium.stress_tolerance;
    for (;;) {
        bool reached = false;
        const bool stable = prep.settle(
            fmt::format("servo compression to {:.4g} kPa, friction {:.3g}", spec.stress / 1e3,
                        prep.friction_now()),
            [&] {
                // Stop 0.002 early: the final equilibrium still densifies a little, unless
                // softer contacts are used here (the unloading then dilates a little).
                const double early = spec.stiffness_factor < 1.0 ? 0.0 : 0.002;
                if (spec.porosity_is_target && prep.porosity() <= spec.porosity + early)
                    return reached = true;
                return prep.stress_error() <= tol;
            },
            0, spec.equilibrium.stage_unbalanced_force_ratio);
        if (!spec.porosity_is_target || reached) break;
        const double n = prep.porosity();
        if (!stable || prep.friction_now() == 0.0) {
            prep.report().warnings.push_back(fmt::format(
                "the target porosity {:.4f} was not reached: {:.4f} at friction {:.3g} under "
                "{:.4g} kPa",
                spec.porosity, n, prep.friction_now(), spec.stress / 1e3));
            prep.say("warning: " + prep.report().warnings.back());
            break;
        }
        const double mu = prep.friction_now() * spec.friction_factor;
        prep.say(fmt::format("porosity {:.4f} > target {:.4f}: friction lowered to {:.3g}", n,
                             spec.porosity, mu < spec.friction_min ? 0.0 : mu));
        prep.set_friction(mu < spec.friction_min ? 0.0 : mu);
    }
    prep.report().final_friction_prep = prep.friction_now();
    // The final equilibrium is found with the softer contacts, where the packing settles in
    // far fewer steps; restoring the stiffness scales every force alike, so the packing
    // stays balanced and only the walls' elastic unloading remains.
    prep.set_friction(material.particle_contact.friction);
    bool eq = prep.settle("equilibrium with the test friction",
                          [&] { return prep.stress_error() <= tol; });
    if (spec.stiffness_factor != 1.0) {
        prep.restore_stiffness(50 * static_cast<std::uint64_t>(spec.equilibrium.check_interval));
        eq = prep.settle("equilibrium with the test stiffness",
                         [&] { return prep.stress_error() <= tol; });
    }
    return eq;
}

/// The specimen is handed over at rest.
void hand_over_at_rest(World& w) {
    auto& p = w.particles();
    std::fill(p.vel.begin(), p.vel.end(), Vec3{});
    std::fill(p.angvel.begin(), p.angvel.end(), Vec3{});
    auto& cl = w.clumps();
    std::fill(cl.vel.begin(), cl.vel.end(), Vec3{});
    std::fill(cl.angvel.begin(), cl.angvel.end(), Vec3{});
    std::fill(cl.angmom.begin(), cl.angmom.end(), Vec3{});
    for (Wall& wall : w.walls()) {
        wall.set_velocity({});
        if (std::holds_alternative<CylinderWall>(wall.shape())) wall.set_radial_velocity(0.0);
    }
    w.set_mean_motion({});
}

/// A box's side walls move each on its own servo, so the packing ends off the axis; it is moved
/// back, walls and all, since a specimen file gives the box's size alone and its walls are built
/// about the axis again (else one wall would start inside the packing and one off it).
void centre_box(World& w, const Container& c) {
    if (c.shape != ContainerShape::box) return;
    const ContainerWalls walls = c.walls_in(w);
    auto point = [&](std::size_t k) {
        return std::get<PlaneWall>(w.wall(walls.lateral[k]).shape()).point;
    };
    w.translate({-0.5 * (point(0).x + point(1).x), -0.5 * (point(2).y + point(3).y), 0.0});
}
} // namespace

GeneratedSpecimen generate(const Gradation& g, const Container& container,
                           const ParticleMaterial& material, const PrepSpec& spec,
                           const Progress& progress, const ClumpMix& clumps) {
    math::Random rng(spec.seed);
    const bool servo = spec.method == PrepMethod::servo;
    const double solid = (1.0 - spec.porosity) * container.volume();
    const std::vector<double> diameters = draw_diameters(g, solid, rng);
    // The servo method grows the particles in a larger vessel and compresses it back.
    Container vessel =
        servo ? container.scaled(std::cbrt((1.0 - spec.porosity) / (1.0 - spec.initial_porosity)))
              : container;
    const double f = spec.insert_radius_fraction;
    // Bodies at full size: spheres (radius) and clumps (geometry, bounding radius).
    std::vector<double> sphere_r;
    std::vector<GrainRecipe> recipes; // drawn in sequence: the same for any thread count
    for (double d : diameters) {
        if (clumps.active() && d >= clumps.from_size)
            recipes.push_back(grain_recipe(clumps, d, rng, "clumps"));
        else
            sphere_r.push_back(0.5 * d);
    }
    const std::vector<ClumpGeometry> grains = build_grains(recipes, progress);
    double r_min = sphere_r.empty() ? std::numeric_limits<double>::infinity() : sphere_r.back();
    double r_max = sphere_r.empty() ? 0.0 : sphere_r.front();
    std::vector<double> bound(grains.size());
    for (std::size_t k = 0; k < grains.size(); ++k) {
        bound[k] = bounding_radius(grains[k]);
        r_max = std::max(r_max, bound[k]);
        for (double r : grains[k].radius) r_min = std::min(r_min, r);
    }
    const Insertion in = insert_bodies(vessel, grains, bound, sphere_r, f, clumps, rng);
    const std::vector<std::size_t>& order = in.order;
    const std::size_t deleted = in.deleted;

    GeneratedSpecimen out{World(preparation_settings(spec, vessel, r_min, r_max)), vessel, {}};
    World& w = out.world;
    auto& table = w.contact_models();
    const auto soil = table.add_material(material.name, material.density);
    const auto steel = table.add_material("wall", 7800.0);
    table.assign(material.name, material.name, material.particle_contact);
    table.assign(material.name, "wall", material.wall_contact);
    for (std::size_t k : order) {
        if (k < grains.size())
            w.add_clump(scaled(grains[k], f), in.at[k], in.turn[k], soil);
        else if (in.keep[k])
            w.add_sphere(in.at[k], f * sphere_r[k - grains.size()], soil);
    }
    vessel.add_walls(w, steel);
    w.prepare();

    Preparation prep(w, out.container, material, spec, progress, r_min, r_max);
    prep.say(fmt::format(
        "{} spheres{} inserted at {:.0f} % of their size in a {} of volume "
        "{:.4g} m³{}",
        sphere_r.size() - deleted,
        grains.empty()
            ? std::string()
            : fmt::format(" and {} clumps ({} pebbles)", grains.size(), w.clumps().member.size()),
        100 * spec.insert_radius_fraction, to_string(vessel.shape), vessel.volume(),
        deleted ? fmt::format("; {} spheres that overlapped a clump deleted", deleted)
                : std::string()));
    prep.set_friction(0.0); // frictionless growth (docs/specimens.md)
    prep.grow(1.0 / spec.insert_radius_fraction, "expansion");
    // Overlaps relax over a few thousand steps; the porosity is measured after that.
    const std::uint64_t relax = 20 * static_cast<std::uint64_t>(spec.equilibrium.check_interval);
    prep.settle(
        "relaxation", [] { return true; }, relax);
    const bool eq = servo ? compress_by_servo(prep, spec, material)
                          : correct_porosity(prep, spec, material, relax);

    hand_over_at_rest(w);
    centre_box(w, out.container);

    PrepReport& r = prep.report();
    const double n = prep.porosity();
    r.method = to_string(spec.method);
    r.seed = spec.seed;
    r.particles = w.body_count();
    r.clumps = w.clumps().size();
    r.pebbles = w.clumps().member.size();
    r.deleted_spheres = deleted;
    r.porosity = n;
    r.void_ratio = n / (1 - n);
    r.coordination = measure::coordination_number(w);
    r.unbalanced_force_ratio = prep.unbalanced_ratio();
    r.wall_stress_error = prep.stress_error();
    r.equilibrium = eq;
    r.steps = w.step_count();
    r.simulated_time = w.time();
    out.report = r;
    return out;
}

const char* to_string(PrepMethod m) {
    return m == PrepMethod::servo ? "servo" : "expansion";
}

} // namespace grainlab::prep

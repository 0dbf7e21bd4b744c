#include "grainlab/io/keys.hpp"

#include <algorithm>
#include <cmath>

namespace grainlab::io {

namespace {
std::string list_of(const std::vector<double>& v) {
    std::string out;
    for (double c : v) out += fmt::format("{}{}", out.empty() ? "" : ", ", c);
    return out;
}

/// A value as a user writes it: stresses in kPa, fractions in %, the rest in SI.
std::string display(double v, Dimension d) {
    if (d == Dimension::stress) return fmt::format("{:.9g} kPa", v / 1e3);
    if (d == Dimension::fraction) return fmt::format("{:.9g} %", 100 * v);
    const char* unit = si_name(d);
    return *unit ? fmt::format("{:.9g} {}", v, unit) : fmt::format("{:.9g}", v);
}

/// "quantity (m; also cm, mm, …)" for the reference's value column.
std::string quantity_text(Dimension d) {
    if (d == Dimension::fraction) return "number (or \"%\")";
    if (*si_name(d) == '\0') return "number";
    return fmt::format("quantity [{}] ({})", si_name(d), unit_names(d));
}
} // namespace

void KeyReader::levels(const char* name, std::vector<double>& out, Dimension d, double lo,
                       double hi, const std::string& range, const char*) {
    if (declare(name)) return;
    const std::string key = name;
    if (!t_.has(key)) {
        if (out.empty()) t_.fail(key, fmt::format("is required; accepted: {}", range));
        return;
    }
    out.clear();
    auto check = [&](double v, const std::string& k) {
        if (!(v >= lo && v <= hi))
            t_.fail(k, fmt::format("= {}; accepted: {}", display(v, d), range));
        out.push_back(v);
    };
    if (const auto* a = t_.node(key).as_array()) {
        if (a->empty()) t_.fail(key, "is an empty list");
        for (std::size_t i = 0; i < a->size(); ++i) {
            const std::string k = fmt::format("{}[{}]", key, i);
            check(t_.quantity(*a->get(i), d, k), k);
            // Each value is a test of its own, in a folder named by it, and a point of a curve
            // through them: two within 1 % share a folder and leave the fit ill-posed.
            for (std::size_t j = 0; j < i; ++j)
                if (std::fabs(out[i] - out[j]) < 0.01 * std::max(out[i], out[j]))
                    t_.fail(k, fmt::format("= {} is within 1 % of value [{}] = {}; each value is "
                                           "a test of its own: give distinct values",
                                           display(out[i], d), j, display(out[j], d)));
        }
    } else {
        check(t_.quantity(t_.node(key), d, key), key);
    }
}

void KeyReader::integers(const char* name, std::vector<std::int64_t>& out, std::int64_t lo,
                         std::int64_t hi, const char*) {
    if (declare(name)) return;
    if (!t_.has(name)) return;
    const toml::array* a = t_.node(name).as_array();
    if (!a) t_.fail(name, fmt::format("must be a list of integers in [{}, {}]", lo, hi));
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string k = fmt::format("{}[{}]", name, i);
        const auto v = a->get(i)->value<std::int64_t>();
        if (!v || !a->get(i)->is_integer()) t_.fail(k, "must be an integer");
        if (*v < lo || *v > hi)
            t_.fail(k, fmt::format("= {}; accepted range: [{}, {}]", *v, lo, hi));
        if (!out.empty() && *v <= out.back())
            t_.fail(k, fmt::format("= {} does not exceed the value before it, {}: the list must "
                                   "increase",
                                   *v, out.back()));
        out.push_back(*v);
    }
}

void KeyReader::spheres(const char* name, std::vector<measure::SphereRegion>& out, const char*) {
    if (declare(name)) return;
    if (!t_.has(name)) return;
    out.clear();
    for (const auto& row : t_.rows(
             name, {Dimension::length, Dimension::length, Dimension::length, Dimension::length}))
        out.push_back({{row[0], row[1], row[2]}, row[3]});
}

void KeyReader::lengths(const char* name, math::Vec3& v, double lo, double hi,
                        const std::string& range, const char*) {
    if (declare(name)) return;
    const toml::array* a = t_.has(name) ? t_.node(name).as_array() : nullptr;
    if (!a || a->size() != 3)
        t_.fail(name, "is required: [x, y, z], e.g. [\"200 mm\", \"200 mm\", \"100 mm\"]");
    double e[3];
    for (std::size_t i = 0; i < 3; ++i) {
        e[i] = t_.quantity(*a->get(i), Dimension::length, name);
        if (!(e[i] >= lo && e[i] <= hi))
            t_.fail(name, fmt::format("edge {} = {} m; accepted range: {}", i, e[i], range));
    }
    v = {e[0], e[1], e[2]};
}

void KeyReader::values(const char* name, std::vector<double>& v, std::size_t n, Dimension d,
                       const char* example, bool required, const char*) {
    if (declare(name)) return;
    if (!t_.has(name)) {
        if (required) t_.fail(name, fmt::format("is required: {} values, e.g. {}", n, example));
        return;
    }
    const toml::array* a = t_.node(name).as_array();
    if (!a || a->size() != n)
        t_.fail(name, fmt::format("must hold {} values, e.g. {}", n, example));
    v.clear();
    for (std::size_t i = 0; i < n; ++i) v.push_back(t_.quantity(*a->get(i), d, name));
}

void KeyReader::spread(const char* name, shapes::Spread& v, Dimension d, bool required,
                       const char*) {
    if (declare(name)) return;
    if (!t_.has(name) && !required) return;
    const toml::array* a = t_.has(name) ? t_.node(name).as_array() : nullptr;
    if (!a || a->size() != 2)
        t_.fail(name, "is required: [mean, standard deviation], e.g. [\"25.5 mm\", \"6.8 mm\"]");
    v = {t_.quantity(*a->get(0), d, name), t_.quantity(*a->get(1), d, name)};
    if (!(v.mean > 0.0) || !(v.sd >= 0.0))
        t_.fail(name, fmt::format("mean {} and deviation {}; accepted: mean > 0, deviation ≥ 0",
                                  v.mean, v.sd));
}

void KeyReader::strength(const char* name, double& v, bool& as_force, const char*) {
    if (declare(name)) return;
    if (!t_.has(name)) t_.fail(name, "is required: a force (\"10 N\") or a stress (\"150 kPa\")");
    const auto* text = t_.node(name).as_string();
    as_force = text && text->get().size() > 1 && text->get().back() == 'N';
    v = t_.number(name, as_force ? Dimension::force : Dimension::stress, {}, 1e-12, 1e12,
                  as_force ? "(0, 1e12] N" : "(0, 1e12] Pa");
}

void KeyWriter::strength(const char* name, double v, bool as_force, const char*) {
    keys_ += as_force ? fmt::format("{} = \"{} N\"\n", name, v)
                      : fmt::format("{} = {}  # Pa\n", name, v);
}

std::string KeyWriter::text() const {
    return fmt::format("[{}]\n{}{}", prefix_, keys_, tables_);
}

void KeyWriter::number(const char* name, double v, Dimension d, double, double, const std::string&,
                       const char*) {
    const char* unit = si_name(d);
    keys_ +=
        *unit ? fmt::format("{} = {}  # {}\n", name, v, unit) : fmt::format("{} = {}\n", name, v);
}

void KeyWriter::levels(const char* name, const std::vector<double>& v, Dimension d, double, double,
                       const std::string&, const char*) {
    const char* unit = si_name(d);
    keys_ += *unit ? fmt::format("{} = [{}]  # {}\n", name, list_of(v), unit)
                   : fmt::format("{} = [{}]\n", name, list_of(v));
}

void KeyWriter::integers(const char* name, const std::vector<std::int64_t>& v, std::int64_t,
                         std::int64_t, const char*) {
    if (v.empty()) return;
    std::string list;
    for (std::int64_t x : v) list += fmt::format("{}{}", list.empty() ? "" : ", ", x);
    keys_ += fmt::format("{} = [{}]\n", name, list);
}

void KeyWriter::rows(const char* name, const std::vector<std::vector<double>>& v,
                     const std::vector<Dimension>& dims, const char*) {
    if (v.empty()) return;
    std::string rows, units;
    for (const auto& r : v) rows += fmt::format("{}[{}]", rows.empty() ? "" : ", ", list_of(r));
    for (Dimension d : dims)
        units += fmt::format("{}{}", units.empty() ? "" : ", ", *si_name(d) ? si_name(d) : "-");
    keys_ += fmt::format("{} = [{}]  # [{}]\n", name, rows, units);
}

void KeyWriter::spheres(const char* name, const std::vector<measure::SphereRegion>& v,
                        const char*) {
    if (v.empty()) return;
    std::string rows;
    for (const auto& m : v)
        rows += fmt::format("{}[{}, {}, {}, {}]", rows.empty() ? "" : ", ", m.centre.x, m.centre.y,
                            m.centre.z, m.radius);
    keys_ += fmt::format("{} = [{}]  # [x, y, z, radius] in m\n", name, rows);
}

std::string KeyReference::text() const {
    if (rows_.empty()) return notes_ + tables_; // only sub-tables: their titles say it all
    return fmt::format("### {}\n\n| key | value | default | accepted | meaning |\n"
                       "|---|---|---|---|---|\n{}{}{}",
                       title_, rows_, notes_.empty() ? "" : "\n" + notes_ + "\n", tables_);
}

void KeyReference::values(const char* name, const std::vector<double>& v, std::size_t n,
                          Dimension d, const char* example, bool required, const char* doc) {
    row(name, fmt::format("{} {} (e.g. {})", n, quantity_text(d), example),
        required ? std::string("required") : fmt::format("[{}]", list_of(v)), "", doc);
}

void KeyReference::strength(const char* name, double, bool, const char* doc) {
    row(name, "force [N] as a string (N, kN, MN), or stress [Pa] (Pa, kPa, MPa, GPa)", "required",
        "(0, 1e12]", doc);
}

void KeyReference::spread(const char* name, const shapes::Spread&, Dimension d, bool required,
                          const char* doc) {
    row(name, fmt::format("[mean, standard deviation], {}", quantity_text(d)),
        required ? "required" : "none", "mean > 0, deviation ≥ 0", doc);
}

void KeyReference::row(const char* name, const std::string& value, const std::string& fallback,
                       const std::string& range, const char* doc) {
    const std::string only = condition_.empty() ? "" : fmt::format(" (with {} only)", condition_);
    rows_ +=
        fmt::format("| `{}` | {} | {} | {} | {}{} |\n", name, value, fallback, range, doc, only);
}

void KeyReference::required(const char* name, double, Dimension d, double, double,
                            const std::string& range, const char* doc) {
    row(name, quantity_text(d), "required", range, doc);
}

void KeyReference::optional(const char* name, const std::optional<double>&, Dimension d, double,
                            double, const std::string& range, const char* doc) {
    row(name, quantity_text(d), "none", range, doc);
}

void KeyReference::computed(const char* name, double, Dimension d, double, double,
                            const std::string& range, const char* default_text, const char* doc) {
    row(name, quantity_text(d), default_text, range, doc);
}

void KeyReference::rows(const char* name, const std::vector<std::vector<double>>&,
                        const std::vector<Dimension>& dims, const char* doc) {
    std::string columns;
    for (Dimension d : dims)
        columns += fmt::format("{}{}", columns.empty() ? "" : ", ", *si_name(d) ? si_name(d) : "-");
    row(name, fmt::format("list of rows [{}]", columns), "none", "", doc);
}

void KeyReference::lengths(const char* name, const math::Vec3&, double, double,
                           const std::string& range, const char* doc) {
    row(name, "[x, y, z] lengths [m]", "required", range, doc);
}

void KeyReference::number(const char* name, double v, Dimension d, double, double,
                          const std::string& range, const char* doc) {
    const char* unit = si_name(d);
    row(name, quantity_text(d), *unit ? fmt::format("{} {}", v, unit) : fmt::format("{}", v), range,
        doc);
}

void KeyReference::levels(const char* name, const std::vector<double>& v, Dimension d, double,
                          double, const std::string& range, const char* doc) {
    std::string values;
    for (double x : v) values += (values.empty() ? "" : ", ") + display(x, d);
    row(name, quantity_text(d) + ", or a list of them", v.empty() ? "required" : values, range,
        doc);
}

void KeyReference::spheres(const char* name, const std::vector<measure::SphereRegion>&,
                           const char* doc) {
    row(name, "list of [x, y, z, radius] lengths [m]", "none", "inside the specimen", doc);
}

} // namespace grainlab::io

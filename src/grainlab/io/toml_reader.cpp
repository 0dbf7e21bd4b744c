#include "grainlab/io/toml_reader.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/base/input_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <vector>

namespace grainlab::io {

namespace {
struct Unit {
    const char* name;
    double factor;
};

const std::vector<Unit>& units(Dimension d) {
    static const std::vector<Unit> none{},
        length{{"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"µm", 1e-6}},
        stress{{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}},
        density{{"kg/m3", 1}, {"kg/m^3", 1}, {"g/cm3", 1e3}},
        memory{{"B", 1}, {"KiB", 1024.0}, {"MiB", 1048576.0}, {"GiB", 1073741824.0}},
        fraction{{"%", 1e-2}}, rate{{"1/s", 1}, {"/s", 1}, {"%/s", 1e-2}, {"%/min", 1e-2 / 60}},
        force{{"N", 1}, {"kN", 1e3}, {"MN", 1e6}},
        speed{{"m/s", 1}, {"mm/s", 1e-3}, {"mm/min", 1e-3 / 60}, {"cm/s", 1e-2}},
        frequency{{"Hz", 1}, {"kHz", 1e3}}, time{{"s", 1}, {"ms", 1e-3}, {"min", 60}, {"h", 3600}},
        stiffness{{"N/m", 1}, {"kN/m", 1e3}, {"MN/m", 1e6}, {"GN/m", 1e9}};
    switch (d) {
    case Dimension::length:
        return length;
    case Dimension::stress:
        return stress;
    case Dimension::density:
        return density;
    case Dimension::memory:
        return memory;
    case Dimension::fraction:
        return fraction;
    case Dimension::rate:
        return rate;
    case Dimension::force:
        return force;
    case Dimension::speed:
        return speed;
    case Dimension::frequency:
        return frequency;
    case Dimension::time:
        return time;
    case Dimension::stiffness:
        return stiffness;
    case Dimension::none:
        return none;
    }
    return none;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t prev = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cur = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] != b[j - 1])});
            prev = cur;
        }
    }
    return row[b.size()];
}
} // namespace

const char* si_name(Dimension d) {
    switch (d) {
    case Dimension::length:
        return "m";
    case Dimension::stress:
        return "Pa";
    case Dimension::density:
        return "kg/m3";
    case Dimension::memory:
        return "B";
    case Dimension::fraction:
        return "";
    case Dimension::rate:
        return "1/s";
    case Dimension::force:
        return "N";
    case Dimension::speed:
        return "m/s";
    case Dimension::frequency:
        return "Hz";
    case Dimension::time:
        return "s";
    case Dimension::stiffness:
        return "N/m";
    case Dimension::none:
        return "";
    }
    return "";
}

std::string unit_names(Dimension d) {
    std::string out;
    for (const Unit& u : units(d)) out += (out.empty() ? "" : ", ") + std::string(u.name);
    return out;
}

std::optional<double> unit_factor(const std::string& unit) {
    for (int d = 0; d <= static_cast<int>(Dimension::stiffness); ++d)
        for (const Unit& u : units(static_cast<Dimension>(d)))
            if (unit == u.name) return u.factor;
    return std::nullopt;
}

QuantityText split_quantity(const std::string& text) {
    QuantityText q;
    const char* begin = text.data() + std::min(text.size(), text.find_first_not_of(' '));
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto [stop, ec] = std::from_chars(begin, end, q.value);
    q.error = ec == std::errc{} && !std::isfinite(q.value) ? std::errc::invalid_argument : ec;
    if (q.error != std::errc{}) return q;
    q.unit.assign(stop, end);
    const auto a = q.unit.find_first_not_of(' '), b = q.unit.find_last_not_of(' ');
    q.unit = a == std::string::npos ? std::string() : q.unit.substr(a, b - a + 1);
    return q;
}

namespace {
/// Deeper nesting than any scenario needs; the parser recurses per level, so a file nested
/// thousands deep would overflow the stack before it could say what is wrong.
constexpr int max_nesting = 64;

/// Throws SetupError naming `where` if `text` nests arrays, inline tables or dotted keys more
/// than max_nesting deep (strings and comments are skipped; a key's depth is its dots).
void check_nesting(const std::string& text, const std::string& where) {
    int depth = 0, dots = 0, line = 1;
    bool in_value = false; // after a key's '=' on this line: dots are decimal points
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"' || c == '\'') { // skip the string, triple-quoted or not
            const bool triple = text.compare(i, 3, std::string(3, c)) == 0;
            const std::string end = triple ? std::string(3, c) : std::string(1, c);
            std::size_t j = i + end.size();
            while (j < text.size() && text.compare(j, end.size(), end) != 0)
                j += (c == '"' && text[j] == '\\') ? 2 : 1;
            line += static_cast<int>(std::count(
                text.begin() + static_cast<std::ptrdiff_t>(i),
                text.begin() + static_cast<std::ptrdiff_t>(std::min(j, text.size())), '\n'));
            i = j + end.size() - 1;
            continue;
        }
        if (c == '#') {
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
            continue;
        }
        if (c == '\n') ++line, dots = 0, in_value = in_value && depth > 0;
        if (c == '=') in_value = true;
        if (c == '.' && !in_value) ++dots;
        if (c == '[' || c == '{') ++depth;
        if (c == ']' || c == '}') --depth;
        if (depth > max_nesting || dots > max_nesting)
            throw SetupError(fmt::format("{}:{}: nested more than {} levels deep (arrays, inline "
                                         "tables or dotted keys); a scenario needs a few",
                                         where, line, max_nesting));
    }
}
} // namespace

TomlReader::TomlReader(const std::string& path) : file_(path) {
    std::ifstream f = open_input_file(path, "a TOML file");
    const std::string text{std::istreambuf_iterator<char>(f), {}};
    check_nesting(text, path);
    try {
        root_ = std::make_shared<toml::table>(toml::parse(text, path));
    } catch (const toml::parse_error& e) {
        const auto& src = e.source();
        throw SetupError(
            fmt::format("{}:{}:{}: {}", path, src.begin.line, src.begin.column, e.description()));
    }
    table_ = root_.get();
}

TomlReader::TomlReader(const std::string& path, const std::vector<std::string>& overrides)
    : TomlReader(path) {
    for (const std::string& o : overrides) {
        const auto eq = o.find('=');
        if (eq == std::string::npos || eq == 0)
            throw SetupError(fmt::format("--set {}: expected key=value", o));
        const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
        toml::table* t = root_.get();
        std::size_t start = 0;
        for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
            const std::string part = key.substr(start, dot - start);
            if (!t->contains(part)) t->insert(part, toml::table{});
            t = (*t)[part].as_table();
            if (!t)
                throw SetupError(fmt::format("--set {}: '{}' is not a table in {}", o, part, path));
        }
        const std::string leaf = key.substr(start);
        try {
            check_nesting(text, "--set " + o);
            toml::table parsed = toml::parse("v = " + text);
            t->insert_or_assign(leaf, *parsed.get("v"));
        } catch (const toml::parse_error&) {
            t->insert_or_assign(leaf, text);
        }
    }
}

TomlReader::TomlReader(const std::string& file, const toml::table& table, std::string prefix)
    : file_(file), table_(&table), prefix_(std::move(prefix)) {}

std::string TomlReader::where(const std::string& key) const {
    return fmt::format("{}: {}{}", file_, prefix_.empty() ? "" : prefix_ + ".", key);
}

void TomlReader::fail(const std::string& key, const std::string& message) const {
    throw SetupError(fmt::format("{}: {}", where(key), message));
}

TomlReader TomlReader::table(const std::string& key) const {
    static const toml::table empty;
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if (!has(key)) {
        TomlReader r(file_, empty, path);
        r.root_ = root_;
        return r;
    }
    const toml::table* t = (*table_)[key].as_table();
    if (!t) fail(key, "must be a table");
    TomlReader r(file_, *t, path);
    r.root_ = root_;
    return r;
}

double TomlReader::quantity(const toml::node& n, Dimension dim, const std::string& key) const {
    if (auto v = n.value<double>()) return *v;
    const auto* s = n.as_string();
    if (!s) fail(key, "must be a number or a quantity such as \"300 mm\"");
    const std::string text = s->get();
    const auto [value, unit, error] = split_quantity(text);
    if (error == std::errc::result_out_of_range)
        fail(key, fmt::format("\"{}\" is beyond the range of a number (about 1e±308)", text));
    if (error != std::errc{}) fail(key, fmt::format("\"{}\" does not start with a number", text));
    if (unit.rfind("\xc2\xa0", 0) == 0)
        fail(key,
             fmt::format("\"{}\": a no-break space before the unit; write a plain space", text));
    if (unit.empty()) return value;
    for (const Unit& u : units(dim))
        if (unit == u.name) return value * u.factor;
    std::string accepted;
    for (const Unit& u : units(dim))
        accepted += (accepted.empty() ? "" : ", ") + std::string(u.name);
    fail(key, fmt::format("unit \"{}\" is not accepted here; accepted: {}", unit,
                          accepted.empty() ? "none (a plain number)" : accepted));
}

double TomlReader::number(const std::string& key, Dimension dim, std::optional<double> fallback,
                          double lo, double hi, const char* range) const {
    if (!has(key)) {
        if (!fallback) fail(key, fmt::format("is required; accepted range: {}", range));
        return *fallback;
    }
    const double v = quantity(*table_->get(key), dim, key);
    if (!(v >= lo && v <= hi) || !std::isfinite(v)) {
        // In the unit the accepted range is written in: a fraction's range is in %.
        const std::string given = dim == Dimension::fraction ? fmt::format("{:.6g} %", 100.0 * v)
                                  : *si_name(dim) ? fmt::format("{:.6g} {}", v, si_name(dim))
                                                  : fmt::format("{:.6g}", v);
        fail(key, fmt::format("= {}; accepted range: {}", given, range));
    }
    return v;
}

std::int64_t TomlReader::integer(const std::string& key, std::optional<std::int64_t> fallback,
                                 std::int64_t lo, std::int64_t hi) const {
    if (!has(key)) {
        if (!fallback) fail(key, fmt::format("is required; accepted range: [{}, {}]", lo, hi));
        return *fallback;
    }
    const auto v = table_->get(key)->value<std::int64_t>();
    if (!v || !table_->get(key)->is_integer()) fail(key, "must be an integer");
    if (*v < lo || *v > hi) fail(key, fmt::format("= {}; accepted range: [{}, {}]", *v, lo, hi));
    return *v;
}

bool TomlReader::boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto v = table_->get(key)->value<bool>();
    if (!v) fail(key, "must be true or false");
    return *v;
}

std::string TomlReader::string(const std::string& key, std::optional<std::string> fallback) const {
    if (!has(key)) {
        if (!fallback) fail(key, "is required (a string)");
        return *fallback;
    }
    const auto v = table_->get(key)->value<std::string>();
    if (!v) fail(key, "must be a string");
    return *v;
}

std::string TomlReader::choice(const std::string& key, const std::vector<std::string>& options,
                               std::optional<std::string> fallback) const {
    std::string list;
    for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
    if (!has(key)) {
        if (!fallback) fail(key, fmt::format("is required; one of: {}", list));
        return *fallback;
    }
    const std::string v = string(key, std::nullopt);
    for (const std::string& o : options)
        if (v == o) return v;
    fail(key, fmt::format("= \"{}\"; one of: {}", v, list));
}

std::vector<std::vector<double>> TomlReader::rows(const std::string& key,
                                                  const std::vector<Dimension>& columns) const {
    const toml::array* a = table_->get(key) ? table_->get(key)->as_array() : nullptr;
    if (!a || a->empty()) fail(key, "must be a non-empty array of rows");
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string k = fmt::format("{}[{}]", key, i);
        const toml::array* row = (*a)[i].as_array();
        if (!row || row->size() != columns.size())
            fail(k, fmt::format("must be a row of {} values", columns.size()));
        std::vector<double> r;
        std::size_t j = 0;
        for (Dimension d : columns) r.push_back(quantity(*row->get(j++), d, k));
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<TomlReader> TomlReader::tables(const std::string& key) const {
    std::vector<TomlReader> out;
    if (!has(key)) return out;
    const toml::array* a = node(key).as_array();
    const std::string full = prefix_.empty() ? key : prefix_ + "." + key;
    if (!a) fail(key, fmt::format("must be an array of tables: [[{}]]", full));
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* t = a->get(i)->as_table();
        if (!t) fail(key, fmt::format("must be an array of tables: [[{}]]", full));
        out.emplace_back(file_, *t, fmt::format("{}[{}]", full, i));
    }
    return out;
}

void TomlReader::only(const std::vector<std::string>& known) const {
    for (const auto& [k, v] : *table_) {
        const std::string key(k.str());
        bool ok = false;
        std::string best;
        std::size_t best_d = 1000;
        for (const std::string& o : known) {
            if (key == o) ok = true;
            const std::size_t d = edit_distance(key, o);
            if (d < best_d) best_d = d, best = o;
        }
        if (!ok)
            fail(key, best_d <= 3 ? fmt::format("unknown key; did you mean '{}'?", best)
                                  : std::string("unknown key"));
    }
}

} // namespace grainlab::io

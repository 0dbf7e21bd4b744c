#include "grainlab/report/report.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/csv_cells.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/output/vtk.hpp"
#include "grainlab/report/rose.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <numeric>
#include <sstream>

namespace grainlab::report {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) throw SetupError(fmt::format("{}: cannot be read", p.string()));
    return {std::istreambuf_iterator<char>(f), {}};
}

/// A JSON string; '<' is escaped too, so that no "</script>" can end the data block early.
std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        case '<':
            out += "\\u003c";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
                out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
            else
                out += c;
        }
    }
    return out + "\"";
}

std::string base64(const void* data, std::size_t n) {
    static constexpr char digits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* b = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve(4 * ((n + 2) / 3));
    for (std::size_t i = 0; i < n; i += 3) {
        const unsigned v =
            (b[i] << 16) | ((i + 1 < n ? b[i + 1] : 0) << 8) | (i + 2 < n ? b[i + 2] : 0);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < n ? digits[v & 63] : '=';
    }
    return out;
}

template <class T>
std::string base64(const std::vector<T>& v) {
    return json_string(base64(v.data(), v.size() * sizeof(T)));
}

/// A table of a run (history.csv, cycles.csv) as {"column": [values…]}, the column names without
/// their units; its first column must be `first`, text when `text_first` (the history's stage);
/// `what` names the table in errors.
std::string table_json(const fs::path& file, const char* what, const char* first, bool text_first) {
    std::istringstream in(read_text(file));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    for (const std::string& head : csv_cells(line)) names.push_back(column_name(head));
    if (names.empty() || names.front() != first)
        throw SetupError(fmt::format("{}: not a lab test's {} (its first column is not {})",
                                     file.string(), what, first));
    std::vector<std::string> columns(names.size());
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const std::vector<std::string> cells = csv_cells(line);
        if (cells.size() < names.size())
            throw SetupError(fmt::format("{}: row {} has {} of {} columns", file.string(), rows + 2,
                                         cells.size(), names.size()));
        for (std::size_t k = 0; k < names.size(); ++k) {
            std::string& c = columns[k];
            if (rows) c += ',';
            if (k == 0 && text_first) {
                c += json_string(cells[k]);
            } else {
                const double v = std::strtod(cells[k].c_str(), nullptr);
                c += std::isfinite(v) ? fmt::format("{:.9g}", v) : "null";
            }
        }
        ++rows;
    }
    std::string out = "{";
    for (std::size_t k = 0; k < names.size(); ++k)
        out += fmt::format("{}{}: [{}]", k ? ", " : "", json_string(names[k]), columns[k]);
    return out + "}";
}

/// The name of the walls' file of a snapshot, from its particles' one.
std::string wall_file(std::string particles) {
    return particles.replace(0, std::string("particles").size(), "walls");
}

/// The name of the contacts' file of a snapshot, from its particles' one.
std::string contact_file(std::string particles) {
    return particles.replace(0, std::string("particles").size(), "contacts");
}

/// The cells of a walls grid that are membrane elements (`membrane`) or rigid walls (not
/// `membrane`), as triangles (a polygon split into a fan from its first point): their points,
/// the triangles on them and each point's displacement from the stress-free shape (a sleeve's;
/// zero for rigid walls) [m]; null when there are none.
std::string surface_json(const output::VtkGrid& g, const std::vector<std::uint8_t>& flag,
                         const std::vector<double>& disp, bool membrane) {
    std::vector<std::int64_t> index(g.point_count(), -1);
    std::vector<float> pos, u;
    std::vector<std::uint32_t> tri;
    const auto point = [&](std::int64_t id) {
        const auto v = static_cast<std::size_t>(id);
        if (index[v] < 0) {
            index[v] = static_cast<std::int64_t>(pos.size() / 3);
            pos.insert(pos.end(), &g.points[3 * v], &g.points[3 * v] + 3);
            u.insert(u.end(), &disp[3 * v], &disp[3 * v] + 3);
        }
        return static_cast<std::uint32_t>(index[v]);
    };
    const auto at = [&](std::int64_t k) { return g.connectivity[static_cast<std::size_t>(k)]; };
    for (std::size_t c = 0; c < g.cell_count(); ++c) {
        if ((flag[c] != 0) != membrane) continue;
        const std::int64_t begin = c ? g.offsets[c - 1] : 0;
        for (std::int64_t k = begin + 1; k + 1 < g.offsets[c]; ++k) {
            tri.push_back(point(at(begin)));
            tri.push_back(point(at(k)));
            tri.push_back(point(at(k + 1)));
        }
    }
    if (tri.empty()) return "null";
    return fmt::format("{{\"triangles\": {}, \"position\": {}, \"index\": {}, "
                       "\"displacement\": {}}}",
                       tri.size() / 3, base64(pos), base64(tri), base64(u));
}

/// A snapshot's `"sleeve": …, "walls": …`: its membrane's and its rigid walls' surfaces
/// (surface_json); both null without a walls file, or in one written before snapshots flagged
/// membranes.
std::string surfaces_json(const fs::path& wf) {
    const auto none = [] { return std::string("\"sleeve\": null, \"walls\": null"); };
    if (!fs::exists(wf)) return none();
    const output::VtkGrid g = output::read_vtu(read_text(wf), wf.string());
    if (std::none_of(g.cell_data.begin(), g.cell_data.end(),
                     [](const output::VtkArray& a) { return a.name == "membrane"; }))
        return none();
    const auto flag = g.cell_array("membrane", wf.string()).values<std::uint8_t>();
    const auto disp = g.point_array("displacement", wf.string()).values<double>();
    return fmt::format("\"sleeve\": {}, \"walls\": {}", surface_json(g, flag, disp, true),
                       surface_json(g, flag, disp, false));
}

/// Snapshot `e` of a series in the folder `snapshots`: its label, the positions, radii and
/// displacements of the particles, the strong force network — the contacts whose normal force
/// is at least the mean (Radjai et al. 1998), strongest first — and the sleeve's and the rigid
/// walls' surfaces.
std::string snapshot_json(const fs::path& snapshots, const output::PvdEntry& e) {
    const fs::path pf = snapshots / e.file, cf = snapshots / contact_file(e.file);
    const output::VtkGrid p = output::read_vtu(read_text(pf), pf.string());
    const output::VtkGrid c = output::read_vtu(read_text(cf), cf.string());

    const std::vector<float> pos(p.points.begin(), p.points.end());
    const auto radius = p.point_array("radius", pf.string()).values<double>();
    const std::vector<float> r(radius.begin(), radius.end());
    const auto disp = p.point_array("displacement", pf.string()).values<float>();
    const auto fn = c.cell_array("normal_force", cf.string()).values<float>();
    double mean = 0.0;
    for (float f : fn) mean += std::abs(f);
    mean = fn.empty() ? 1.0 : mean / static_cast<double>(fn.size());
    std::vector<std::uint32_t> strong;
    for (std::uint32_t k = 0; k < fn.size(); ++k)
        if (std::abs(fn[k]) >= mean) strong.push_back(k);
    std::stable_sort(strong.begin(), strong.end(), [&](std::uint32_t a, std::uint32_t b) {
        return std::abs(fn[a]) > std::abs(fn[b]);
    });
    std::vector<std::uint32_t> a, b;
    std::vector<float> force;
    for (std::uint32_t k : strong) {
        a.push_back(static_cast<std::uint32_t>(c.connectivity[2 * k]));
        b.push_back(static_cast<std::uint32_t>(c.connectivity[2 * k + 1]));
        force.push_back(fn[k]);
    }
    return fmt::format("{{\"label\": {:.9g}, \"count\": {}, \"position\": {}, \"radius\": {}, "
                       "\"displacement\": {}, \"chains\": {{\"count\": {}, \"mean\": {:.9g}, "
                       "\"a\": {}, \"b\": {}, \"force\": {}}}, {}}}",
                       e.time, p.point_count(), base64(pos), base64(r), base64(disp), strong.size(),
                       mean, base64(a), base64(b), base64(force),
                       surfaces_json(snapshots / wall_file(e.file)));
}

/// The page embeds at most this much of a test's snapshots, so that it stays a few MB.
constexpr std::size_t embedded_snapshot_bytes = std::size_t{12} << 20;

/// The snapshots of a test folder the page's slider steps through, first to last: every one
/// while they fit in embedded_snapshot_bytes, else as many as fit (at least the last), evenly
/// spaced from the first to the last. Empty without snapshots.
std::string snapshots_json(const fs::path& dir) {
    const fs::path pvd = dir / "snapshots" / "particles.pvd";
    if (!fs::exists(pvd)) return "[]";
    const auto entries = output::read_pvd(read_text(pvd), pvd.string());
    if (entries.empty()) return "[]";
    const std::string last = snapshot_json(pvd.parent_path(), entries.back());
    const std::size_t all = entries.size();
    const std::size_t n = std::clamp<std::size_t>(embedded_snapshot_bytes / last.size(), 1, all);
    std::string out;
    std::size_t previous = all; // none yet
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = n == 1 ? all - 1 : (j * (all - 1) + (n - 1) / 2) / (n - 1);
        if (k == previous) continue;
        previous = k;
        out += (out.empty() ? "" : ", ") +
               (k + 1 == all ? last : snapshot_json(pvd.parent_path(), entries[k]));
    }
    return "[" + out + "]";
}

/// The roses of contact normals (rose.hpp) at the first snapshot, the start of shearing
/// ("initial"), and at the last ("final"), with their labels; null without two snapshots whose
/// contacts have normals (files written before the snapshots held them).
std::string roses_json(const fs::path& dir) {
    const fs::path pvd = dir / "snapshots" / "particles.pvd";
    if (!fs::exists(pvd)) return "null";
    const auto entries = output::read_pvd(read_text(pvd), pvd.string());
    if (entries.size() < 2) return "null";
    std::string out = "{";
    for (const output::PvdEntry* e : {&entries.front(), &entries.back()}) {
        const fs::path cf = pvd.parent_path() / contact_file(e->file);
        const output::VtkGrid c = output::read_vtu(read_text(cf), cf.string());
        if (std::none_of(c.cell_data.begin(), c.cell_data.end(),
                         [](const output::VtkArray& a) { return a.name == "normal"; }))
            return "null";
        const auto rose = normal_rose(c.cell_array("normal", cf.string()).values<float>(),
                                      c.cell_array("normal_force", cf.string()).values<float>());
        std::string bands;
        for (const double r : rose) bands += fmt::format("{}{:.6g}", bands.empty() ? "" : ",", r);
        out += fmt::format("{}\"{}\": {{\"label\": {:.9g}, \"bands\": [{}]}}",
                           e == &entries.front() ? "" : ", ",
                           e == &entries.front() ? "initial" : "final", e->time, bands);
    }
    return out + "}";
}

/// A test's folder: its summary, history, cycles (a cyclic test's cycles.csv; null without),
/// snapshots and roses of contact normals.
std::string test_json(const fs::path& dir, const std::string& name) {
    const fs::path cycles = dir / "cycles.csv";
    return fmt::format("{{\"name\": {}, \"summary\": {}, \"history\": {}, \"cycles\": {}, "
                       "\"snapshots\": {}, \"roses\": {}}}",
                       json_string(name), read_text(dir / "summary.json"),
                       table_json(dir / "history.csv", "history", "stage", true),
                       fs::exists(cycles) ? table_json(cycles, "cycles", "cycle", false) : "null",
                       snapshots_json(dir), roses_json(dir));
}

/// The numbers in a name, in order ("100kPa-q8kPa": 100, 8).
std::vector<double> numbers_in(const std::string& name) {
    std::vector<double> out;
    for (const char* c = name.c_str(); *c;) {
        if (std::isdigit(static_cast<unsigned char>(*c))) {
            char* end = nullptr;
            out.push_back(std::strtod(c, &end));
            c = end;
        } else {
            ++c;
        }
    }
    return out;
}

/// The folder's own name, also when given as "runs/x/" or ".".
std::string folder_name(const fs::path& run) {
    fs::path p = fs::absolute(run).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return p.filename().string();
}

/// The tests of a run folder, each with its name: the folder itself (one test, name "") or its
/// sub-folders with a history.csv, by the numbers in their names. Throws SetupError when there
/// is none.
std::vector<std::pair<fs::path, std::string>> tests_of(const fs::path& run) {
    std::vector<std::pair<fs::path, std::string>> tests; // folder, name
    if (fs::exists(run / "history.csv")) {
        tests.emplace_back(run, "");
    } else if (fs::is_directory(run)) {
        for (const auto& e : fs::directory_iterator(run))
            if (e.is_directory() && fs::exists(e.path() / "history.csv"))
                tests.emplace_back(e.path(), e.path().filename().string());
        // "100kPa" before "1000kPa" and after "50kPa", "100kPa-q8kPa" before "100kPa-q16kPa":
        // by the numbers in the name, in turn.
        std::sort(tests.begin(), tests.end(), [](const auto& x, const auto& y) {
            return numbers_in(x.second) < numbers_in(y.second);
        });
    }
    if (tests.empty())
        throw SetupError(fmt::format(
            "{}: not a run folder (no history.csv in it or in a sub-folder)", run.string()));
    return tests;
}

/// The test type a test's summary.json names ("test": "triaxial").
std::string test_type(const fs::path& test) {
    const std::string summary = read_text(test / "summary.json");
    const std::string key = "\"test\": \"";
    const std::size_t at = summary.find(key);
    if (at == std::string::npos)
        throw SetupError(fmt::format("{}: names no test type", (test / "summary.json").string()));
    const std::size_t from = at + key.size();
    return summary.substr(from, summary.find('"', from) - from);
}

/// A run's scenario as run, "(none)" without one.
std::string scenario_text(const fs::path& run) {
    const fs::path scenario = run / "scenario.toml";
    return fs::exists(scenario) ? read_text(scenario) : std::string("(none)");
}

/// A run's grading curves (grading.csv) as {"run": name, "table": {…}}; empty without them.
std::string grading_json(const fs::path& run, const std::string& name) {
    const fs::path g = run / "grading.csv";
    if (!fs::exists(g)) return "";
    return fmt::format("{{\"run\": {}, \"table\": {}}}", json_string(name),
                       table_json(g, "grading curves", "curve", true));
}

/// The page's data: `title`, the runs' folders, the scenario text, the combined summary, the
/// tests' JSON, the grading curves' JSON, the names of the runs compared (none for one run)
/// and the laboratory curves.
std::string page_data(const std::string& title, const std::string& folders,
                      const std::string& scenario, const std::string& summary,
                      const std::string& tests, const std::string& gradings,
                      const std::string& compared, const std::string& lab_json) {
    return fmt::format(
        "{{\"title\": {}, \"folder\": {}, \"generated\": {}, \"scenario\": {}, \"summary\": {}, "
        "\"tests\": [{}], \"gradings\": [{}], \"compared\": [{}], \"lab\": {}}}",
        json_string(title), json_string(folders),
        json_string(fmt::format("made by grainlab on {:%Y-%m-%d %H:%M} UTC",
                                std::chrono::system_clock::now())),
        json_string(scenario), summary, tests, gradings, compared, lab_json);
}

} // namespace

std::string report_html(const fs::path& run, const std::string& lab_json) {
    std::string list;
    for (const auto& [dir, name] : tests_of(run))
        list += (list.empty() ? "" : ", ") + test_json(dir, name);
    const std::string summary =
        fs::exists(run / "summary.json") ? read_text(run / "summary.json") : "{}";
    const std::string name = folder_name(run);
    return page_html("grainlab report",
                     page_data(name, run.string(), scenario_text(run), summary, list,
                               grading_json(run, name), "", lab_json),
                     page_script());
}

std::string comparison_html(const std::vector<fs::path>& runs, const std::string& lab_json) {
    std::vector<std::string> names;
    std::string type, first, list, scenarios, gradings, compared;
    for (const fs::path& run : runs) {
        // The folder as given, without a trailing separator: unique where the folders are.
        std::string name = run.lexically_normal().string();
        while (name.size() > 1 && name.back() == '/') name.pop_back();
        if (std::find(names.begin(), names.end(), name) != names.end())
            throw SetupError(fmt::format("{}: given twice to compare", run.string()));
        names.push_back(name);
        const auto tests = tests_of(run);
        const std::string t = test_type(tests.front().first);
        if (type.empty()) type = t, first = name;
        if (t != type)
            throw SetupError(fmt::format("{}: {} tests, where {} holds {} tests: a comparison "
                                         "shows runs of one test type",
                                         name, t, first, type));
        for (const auto& [dir, test] : tests)
            list += (list.empty() ? "" : ", ") +
                    test_json(dir, test.empty() ? name : name + " " + test);
        scenarios +=
            fmt::format("{}# {}\n{}", scenarios.empty() ? "" : "\n", name, scenario_text(run));
        const std::string g = grading_json(run, name);
        if (!g.empty()) gradings += (gradings.empty() ? "" : ", ") + g;
        compared += (compared.empty() ? "" : ", ") + json_string(name);
    }
    std::string folders;
    for (const std::string& n : names) folders += (folders.empty() ? "" : ", ") + n;
    return page_html(
        "grainlab comparison",
        page_data(folders, folders, scenarios, "{}", list, gradings, compared, lab_json),
        page_script());
}

std::string page_html(const std::string& title, const std::string& data_json,
                      const std::string& script) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
           "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
           "<title>" +
           title +
           "</title>\n</head>\n<body>\n<script id=\"grainlab-data\" "
           "type=\"application/json\">" +
           data_json + "</script>\n<script>\n" + script + "\n</script>\n</body>\n</html>\n";
}

fs::path write_report(const fs::path& run, const std::string& lab_json) {
    const fs::path out = run / "report.html";
    write_atomic(out.string(), report_html(run, lab_json));
    return out;
}

void write_comparison(const std::vector<fs::path>& runs, const fs::path& out,
                      const std::string& lab_json) {
    write_atomic(out.string(), comparison_html(runs, lab_json));
}

} // namespace grainlab::report

#include "grainlab/io/packing.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/input_file.hpp"

#include <cmath>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>
#include <zlib.h>

namespace grainlab::io {

namespace {
std::string read_all(const std::string& path) {
    check_input_file(path, "a packing file");
    gzFile f = gzopen(path.c_str(), "rb"); // zlib reads uncompressed files as they are
    if (!f) throw std::runtime_error(fmt::format("{}: cannot open", path));
    std::string data;
    char buf[1 << 16];
    int got = 0;
    while ((got = gzread(f, buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(got));
    const bool failed = got < 0;
    gzclose(f);
    if (failed) throw std::runtime_error(fmt::format("{}: read error (corrupt gzip?)", path));
    return data;
}

std::optional<std::pair<math::Vec3, math::Vec3>> parse_box(const std::string& comment) {
    const auto at = comment.find("box ");
    if (at == std::string::npos) return std::nullopt;
    std::istringstream in(comment.substr(at + 4));
    double v[6];
    for (double& x : v)
        if (!(in >> x)) return std::nullopt;
    return std::pair{math::Vec3{v[0], v[2], v[4]}, math::Vec3{v[1], v[3], v[5]}};
}

/// `text` as a gzip stream (zlib's deflate with the gzip wrapper).
std::string gzip(const std::string& text, const std::string& path) {
    z_stream z{};
    if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error(fmt::format("{}: cannot start compressing", path));
    std::string out(deflateBound(&z, text.size()), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    z.avail_in = static_cast<uInt>(text.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    if (rc != Z_STREAM_END) throw std::runtime_error(fmt::format("{}: compression failed", path));
    return out;
}
} // namespace

Packing read_packing(const std::string& path) {
    const std::string data = read_all(path);
    Packing out;
    std::istringstream lines(data);
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(lines, line)) {
        ++lineno;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos) continue;
        if (line[first] == '#') {
            if (!out.box) out.box = parse_box(line);
            continue;
        }
        std::istringstream in(line);
        Sphere s{};
        if (!(in >> s.centre.x >> s.centre.y >> s.centre.z >> s.radius))
            throw std::runtime_error(fmt::format("{}:{}: expected four numbers 'x y z r', got '{}'",
                                                 path, lineno, line));
        if (!(s.radius > 0.0) || !math::is_finite(s.centre) || !std::isfinite(s.radius))
            throw std::runtime_error(fmt::format(
                "{}:{}: radius must be > 0 and coordinates finite, got '{}'", path, lineno, line));
        out.spheres.push_back(s);
    }
    if (out.spheres.empty()) throw std::runtime_error(fmt::format("{}: no spheres", path));
    return out;
}

void write_packing(const std::string& path, const Packing& packing, const std::string& origin) {
    std::string text = "# x y z r (m)";
    if (packing.box) {
        const auto& [lo, hi] = *packing.box;
        text += fmt::format("; box {:.9e} {:.9e} {:.9e} {:.9e} {:.9e} {:.9e}", lo.x, hi.x, lo.y,
                            hi.y, lo.z, hi.z);
    }
    text += fmt::format("; N {}; {}\n", packing.spheres.size(), origin);
    for (const Sphere& s : packing.spheres)
        text += fmt::format("{:.12e} {:.12e} {:.12e} {:.12e}\n", s.centre.x, s.centre.y, s.centre.z,
                            s.radius);
    const bool gz = path.size() > 3 && path.ends_with(".gz");
    write_atomic(path, gz ? gzip(text, path) : text);
}

} // namespace grainlab::io

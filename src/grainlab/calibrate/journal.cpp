#include "grainlab/calibrate/journal.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/calibrate/json_numbers.hpp"

#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace grainlab::calibrate {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
/// Appends `line` and a newline and flushes them to the disk.
void append_line(const fs::path& path, const std::string& line) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
    const std::string text = line + "\n";
    const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                    ::fsync(fd) == 0;
    ::close(fd);
    if (!ok)
        throw std::runtime_error(fmt::format("{}: cannot be written (disk full?)", path.string()));
}
} // namespace

bool same_point(const Evaluation& e, const Point& u, int specimen) {
    return e.specimen == specimen && e.u == u;
}

Journal::Journal(const fs::path& path, const std::string& print, bool restart) : path_(path) {
    if (restart) fs::remove(path);
    std::ifstream f(path);
    std::string line;
    if (f && std::getline(f, line)) {
        const json head = json::parse(line, nullptr, false);
        if (head.is_discarded() || !head.contains("fingerprint") || head["fingerprint"] != print)
            throw SetupError(fmt::format(
                "{}: this journal belongs to another calibration (its file, scenario, "
                "preparation or curves changed since it began); give --overwrite to begin "
                "again, or --out DIR",
                path.string()));
        while (std::getline(f, line)) {
            const json j = json::parse(line, nullptr, false);
            if (j.is_discarded() || !j.contains("u")) {
                ++torn_;
                continue;
            }
            Evaluation e;
            e.u = numbers_of_json(j["u"]);
            e.specimen = j.value("specimen", 0);
            e.role = j.value("role", "");
            e.run = j.value("run", 0);
            e.ok = j.value("ok", false);
            for (const json& s : j["samples"]) e.samples.push_back(numbers_of_json(s));
            e.wall_s = j.value("wall_s", 0.0);
            entries_.push_back(std::move(e));
        }
        return;
    }
    fs::create_directories(path.parent_path());
    append_line(path, json{{"fingerprint", print}}.dump());
}

void Journal::append(const Evaluation& e) {
    json samples = json::array();
    for (const auto& s : e.samples) samples.push_back(json_numbers(s));
    append_line(path_, json{{"run", e.run},
                            {"role", e.role},
                            {"specimen", e.specimen},
                            {"u", json_numbers(e.u)},
                            {"ok", e.ok},
                            {"wall_s", e.wall_s},
                            {"samples", samples}}
                           .dump());
    entries_.push_back(e);
}

std::string fingerprint(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return fmt::format("{:016x}", h);
}

} // namespace grainlab::calibrate

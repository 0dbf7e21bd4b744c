#include "grainlab/base/atomic_file.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace grainlab {

void write_atomic(const std::string& path, const std::string& text) {
    const std::string tmp = fmt::format("{}.tmp-{}", path, ::getpid());
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) throw std::runtime_error(fmt::format("{}: could not write", tmp));
    }
    std::filesystem::rename(tmp, path);
}

} // namespace grainlab

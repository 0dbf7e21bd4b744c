#include "grainlab/output/vtk.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <regex>
#include <stdexcept>
#include <zlib.h>

namespace grainlab::output {

namespace {

std::size_t type_size(const std::string& type, const std::string& what) {
    if (type == "Float32" || type == "Int32") return 4;
    if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
    if (type == "UInt8") return 1;
    throw std::runtime_error(fmt::format("{}: unsupported VTK data type {}", what, type));
}

template <class T>
void put(std::string& out, T v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// One array as vtkZLibDataCompressor blocks behind their UInt64 header.
std::string compressed(const std::string& raw, int level) {
    const std::size_t n_blocks = (raw.size() + block_size - 1) / block_size;
    const std::size_t last = raw.size() % block_size; // 0: the last block is full
    std::vector<std::string> blocks(n_blocks);
    for (std::size_t b = 0; b < n_blocks; ++b) {
        const std::size_t len = std::min(block_size, raw.size() - b * block_size);
        uLongf bound = compressBound(len);
        blocks[b].resize(bound);
        if (compress2(reinterpret_cast<Bytef*>(blocks[b].data()), &bound,
                      reinterpret_cast<const Bytef*>(raw.data() + b * block_size), len,
                      level) != Z_OK)
            throw std::runtime_error("zlib compression failed");
        blocks[b].resize(bound);
    }
    std::string out;
    put<std::uint64_t>(out, n_blocks);
    put<std::uint64_t>(out, block_size);
    put<std::uint64_t>(out, last);
    for (const auto& b : blocks) put<std::uint64_t>(out, b.size());
    for (const auto& b : blocks) out += b;
    return out;
}

std::string decompressed(const std::string& data, std::size_t at, const std::string& what) {
    auto word = [&](std::size_t k) {
        std::uint64_t v;
        if (at + 8 * (k + 1) > data.size())
            throw std::runtime_error(fmt::format("{}: appended data ends early", what));
        std::memcpy(&v, data.data() + at + 8 * k, 8);
        return v;
    };
    const std::uint64_t n_blocks = word(0), full = word(1), last = word(2);
    std::string out;
    std::size_t pos = at + 8 * (3 + n_blocks);
    for (std::uint64_t b = 0; b < n_blocks; ++b) {
        const std::uint64_t csize = word(3 + b);
        const std::uint64_t usize = (b + 1 == n_blocks && last != 0) ? last : full;
        if (pos + csize > data.size())
            throw std::runtime_error(fmt::format("{}: appended data ends early", what));
        const std::size_t start = out.size();
        out.resize(start + usize);
        uLongf len = usize;
        if (uncompress(reinterpret_cast<Bytef*>(out.data() + start), &len,
                       reinterpret_cast<const Bytef*>(data.data() + pos), csize) != Z_OK ||
            len != usize)
            throw std::runtime_error(fmt::format("{}: corrupt compressed block", what));
        pos += csize;
    }
    return out;
}

struct Layout {
    std::string xml;      ///< the header with every DataArray's offset
    std::string appended; ///< the blocks
    int level;
    void array(const VtkArray& a, const std::string& indent) {
        xml += fmt::format("{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                           "format=\"appended\" offset=\"{}\"/>\n",
                           indent, a.type, a.name, a.components, appended.size());
        appended += compressed(a.bytes, level);
    }
};

const VtkArray& find(const std::vector<VtkArray>& v, const std::string& name,
                     const std::string& what) {
    for (const auto& a : v)
        if (a.name == name) return a;
    throw std::runtime_error(fmt::format("{}: no data array named {}", what, name));
}

std::string attribute(const std::string& tag, const std::string& key) {
    const std::string k = " " + key + "=\"";
    const auto a = tag.find(k);
    if (a == std::string::npos) return {};
    const auto b = tag.find('"', a + k.size());
    return tag.substr(a + k.size(), b - a - k.size());
}

} // namespace

std::size_t VtkArray::tuples() const {
    return bytes.size() / type_size(type, name) / static_cast<std::size_t>(components);
}

void VtkArray::check_size(std::size_t value_size) const {
    if (type_size(type, name) != value_size)
        throw std::runtime_error(
            fmt::format("data array {} holds {}, not values of {} bytes", name, type, value_size));
}

void VtkGrid::add_cell(CellType type, std::initializer_list<std::int64_t> point_ids) {
    connectivity.insert(connectivity.end(), point_ids);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(static_cast<std::uint8_t>(type));
}

void VtkGrid::add_vertex_cells() {
    for (std::size_t k = 0; k < point_count(); ++k)
        add_cell(CellType::vertex, {static_cast<std::int64_t>(k)});
}

const VtkArray& VtkGrid::point_array(const std::string& name, const std::string& what) const {
    return find(point_data, name, what);
}
const VtkArray& VtkGrid::cell_array(const std::string& name, const std::string& what) const {
    return find(cell_data, name, what);
}

std::string vtu_text(const VtkGrid& g, int level) {
    Layout l{{}, {}, level};
    l.xml = fmt::format("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
                        "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
                        "compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n<Piece "
                        "NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n",
                        g.point_count(), g.cell_count());
    l.xml += "<PointData>\n";
    for (const auto& a : g.point_data) l.array(a, "  ");
    l.xml += "</PointData>\n<CellData>\n";
    for (const auto& a : g.cell_data) l.array(a, "  ");
    l.xml += "</CellData>\n<Points>\n";
    l.array(make_array("Points", g.points, 3), "  ");
    l.xml += "</Points>\n<Cells>\n";
    l.array(make_array("connectivity", g.connectivity), "  ");
    l.array(make_array("offsets", g.offsets), "  ");
    l.array(make_array("types", g.types), "  ");
    l.xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    return l.xml + l.appended + "\n</AppendedData>\n</VTKFile>\n";
}

VtkGrid read_vtu(const std::string& text, const std::string& what) {
    const std::string marker = "<AppendedData encoding=\"raw\">";
    const auto m = text.find(marker);
    if (text.find("compressor=\"vtkZLibDataCompressor\"") == std::string::npos ||
        text.find("header_type=\"UInt64\"") == std::string::npos || m == std::string::npos)
        throw std::runtime_error(
            fmt::format("{}: not a zlib-compressed appended VTU file as grainlab writes", what));
    const auto data = text.find('_', m + marker.size());
    if (data == std::string::npos)
        throw std::runtime_error(fmt::format("{}: no appended data", what));
    const std::string header = text.substr(0, m);

    VtkGrid g;
    std::string section;
    std::size_t pos = 0;
    while ((pos = header.find('<', pos)) != std::string::npos) {
        const auto end = header.find('>', pos);
        const std::string tag = header.substr(pos, end - pos + 1);
        pos = end;
        for (const char* s : {"PointData", "CellData", "Points", "Cells"})
            if (tag.rfind(std::string("<") + s, 0) == 0 &&
                (tag[std::strlen(s) + 1] == '>' || tag[std::strlen(s) + 1] == ' '))
                section = s;
        if (tag.rfind("<DataArray", 0) != 0) continue;
        VtkArray a{attribute(tag, "Name"), attribute(tag, "type"), 1, {}};
        if (const auto c = attribute(tag, "NumberOfComponents"); !c.empty())
            a.components = std::stoi(c);
        a.bytes = decompressed(text, data + 1 + std::stoull(attribute(tag, "offset")), what);
        if (section == "PointData")
            g.point_data.push_back(std::move(a));
        else if (section == "CellData")
            g.cell_data.push_back(std::move(a));
        else if (section == "Points")
            g.points = a.values<double>();
        else if (a.name == "connectivity")
            g.connectivity = a.values<std::int64_t>();
        else if (a.name == "offsets")
            g.offsets = a.values<std::int64_t>();
        else if (a.name == "types")
            g.types = a.values<std::uint8_t>();
    }
    return g;
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& e : entries)
        s += fmt::format("  <DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", e.time,
                         e.file);
    return s + "</Collection>\n</VTKFile>\n";
}

std::vector<PvdEntry> read_pvd(const std::string& text, const std::string& what) {
    static const std::regex line("<DataSet timestep=\"([^\"]+)\" part=\"0\" file=\"([^\"]+)\"/>");
    std::vector<PvdEntry> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), line);
         it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[1].str()), (*it)[2].str()});
    if (out.empty() && text.find("<Collection>") == std::string::npos)
        throw std::runtime_error(fmt::format("{}: not a .pvd collection", what));
    return out;
}

} // namespace grainlab::output

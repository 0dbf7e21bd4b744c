#pragma once
// VTK XML unstructured grids (.vtu) and their time series (.pvd), as ParaView opens them.
//
// Files are written in VTK's "appended raw" encoding with zlib compression (vtkZLibDataCompressor,
// UInt64 headers): every data array is split into blocks of `block_size` bytes, each compressed on
// its own, preceded by the header [number of blocks, block size, size of the last block, compressed
// size of each block]. The reader here reads exactly what the writer writes (the report reads the
// last snapshot back); other programs (ParaView, meshio) read them as any VTK file.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace grainlab::output {

/// VTK cell types used here.
enum class CellType : std::uint8_t { vertex = 1, line = 3, polygon = 7 };

/// One named data array of points or cells: raw little-endian values and their VTK type.
struct VtkArray {
    std::string name;
    std::string type; ///< VTK's name: Float32, Float64, Int32, Int64, UInt8, UInt64
    int components = 1;
    std::string bytes;

    std::size_t tuples() const;
    /// The values as T (which must match `type`'s size); throws std::runtime_error otherwise.
    template <class T>
    std::vector<T> values() const {
        static_assert(std::is_arithmetic_v<T>);
        check_size(sizeof(T));
        std::vector<T> out(bytes.size() / sizeof(T));
        std::memcpy(out.data(), bytes.data(), bytes.size());
        return out;
    }

  private:
    void check_size(std::size_t value_size) const;
};

/// The VTK type name of an arithmetic type.
template <class T>
constexpr const char* vtk_type() {
    if constexpr (std::is_same_v<T, float>) return "Float32";
    if constexpr (std::is_same_v<T, double>) return "Float64";
    if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
    if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
    if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
    if constexpr (std::is_same_v<T, std::uint64_t>) return "UInt64";
}

template <class T>
VtkArray make_array(std::string name, const std::vector<T>& v, int components = 1) {
    VtkArray a{std::move(name), vtk_type<T>(), components, {}};
    a.bytes.assign(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    return a;
}

/// Points, cells and their data: one piece of an unstructured grid.
struct VtkGrid {
    std::vector<double> points; ///< x, y, z of each point
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> offsets; ///< end of each cell in `connectivity`
    std::vector<std::uint8_t> types;
    std::vector<VtkArray> point_data, cell_data;

    std::size_t point_count() const { return points.size() / 3; }
    std::size_t cell_count() const { return types.size(); }
    void add_cell(CellType type, std::initializer_list<std::int64_t> point_ids);
    /// One vertex cell per point (ParaView then shows bare points in every representation).
    void add_vertex_cells();
    /// The point (or cell) array named `name`; throws std::runtime_error naming `what` if absent.
    const VtkArray& point_array(const std::string& name, const std::string& what) const;
    const VtkArray& cell_array(const std::string& name, const std::string& what) const;
};

constexpr std::size_t block_size = 1 << 20;

/// The .vtu file of a grid: appended raw, zlib-compressed at `level` (1 fastest … 9 smallest).
std::string vtu_text(const VtkGrid& grid, int level = 6);
/// Reads a .vtu written by vtu_text; `what` names the file in errors (std::runtime_error).
VtkGrid read_vtu(const std::string& text, const std::string& what);

/// One entry of a .pvd collection.
struct PvdEntry {
    double time = 0.0;
    std::string file; ///< relative to the .pvd
};
std::string pvd_text(const std::vector<PvdEntry>& entries);
/// Reads the entries of a .pvd written by pvd_text (one DataSet per line).
std::vector<PvdEntry> read_pvd(const std::string& text, const std::string& what);

} // namespace grainlab::output

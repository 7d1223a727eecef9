#pragma once
// ParaView's VTK XML unstructured grid (.vtu), written with base64-encoded binary arrays so that
// files stay small and lose no precision.  Written atomically (output/atomic_file.h).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace beltsim::output {

// VTK cell type numbers used here.
enum class VtkCell : std::uint8_t
{
  vertex = 1,
  triangle = 5
};

struct VtuArray
{
  std::string name;           // include the unit, e.g. "velocity [m/s]"
  int components = 1;         // 1 (scalar) or 3 (vector)
  std::vector<double> values; // components per point or cell, interleaved
};

// One piece: points, cells of one type, and point and cell data.
struct VtuGrid
{
  std::vector<double> points; // x, y, z per point [m]
  VtkCell cell_type = VtkCell::vertex;
  std::vector<std::int64_t> connectivity; // point indices, nodes_per_cell() per cell
  std::vector<VtuArray> point_data, cell_data;

  std::size_t n_points() const { return points.size() / 3; }
  int nodes_per_cell() const { return cell_type == VtkCell::vertex ? 1 : 3; }
  std::size_t n_cells() const { return connectivity.size() / nodes_per_cell(); }
};

// Throws std::invalid_argument if an array's length does not match its points or cells, or a
// cell names a point that does not exist; nothing is written then.
void write_vtu(const std::filesystem::path& target, const VtuGrid& grid);

// The parallel index (.pvtu) of pieces written with write_vtu, each with the arrays of `layout`
// (whose values are not read); `pieces` are relative to the .pvtu's folder.
void write_pvtu(const std::filesystem::path& target, const VtuGrid& layout,
                const std::vector<std::string>& pieces);

// Standard base64 (RFC 4648) of raw bytes, as VTK's "binary" format expects.
std::string base64(std::span<const unsigned char> bytes);

} // namespace beltsim::output

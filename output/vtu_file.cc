#include "output/vtu_file.h"

#include "output/atomic_file.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace beltsim::output {

std::string base64(std::span<const unsigned char> bytes)
{
  static constexpr char digits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | bytes[i + 1] << 8 | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6)
      out += digits[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const unsigned v = bytes[i] << 16 | (rest == 2 ? bytes[i + 1] << 8 : 0);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += rest == 2 ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// VTK binary inline data: a UInt64 byte count, then the values, all base64-encoded together.
template <class T>
std::string encoded(const std::vector<T>& values)
{
  const std::uint64_t n = values.size() * sizeof(T);
  std::vector<unsigned char> bytes(sizeof n + n);
  std::memcpy(bytes.data(), &n, sizeof n);
  if (n > 0)
    std::memcpy(bytes.data() + sizeof n, values.data(), n);
  return base64(bytes);
}

template <class T>
void data_array(std::ostream& out, const char* type, const std::string& name, int components,
                const std::vector<T>& values)
{
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"binary\">\n          " << encoded(values)
      << "\n        </DataArray>\n";
}

void arrays(std::ostream& out, const char* tag, const std::vector<VtuArray>& list,
            std::size_t count)
{
  out << "      <" << tag << ">\n";
  for (const VtuArray& a : list) {
    if (a.values.size() != count * static_cast<std::size_t>(a.components))
      throw std::invalid_argument("write_vtu: array '" + a.name + "' has " +
                                  std::to_string(a.values.size()) + " values for " +
                                  std::to_string(count) + " entries of " +
                                  std::to_string(a.components) + " components");
    data_array(out, "Float64", a.name, a.components, a.values);
  }
  out << "      </" << tag << ">\n";
}

} // namespace

void write_vtu(const std::filesystem::path& target, const VtuGrid& grid)
{
  if (grid.points.size() % 3 != 0 || grid.connectivity.size() % grid.nodes_per_cell() != 0)
    throw std::invalid_argument("write_vtu: incomplete points or cells");
  const std::size_t n_points = grid.n_points(), n_cells = grid.n_cells();
  for (std::int64_t k : grid.connectivity)
    if (k < 0 || static_cast<std::size_t>(k) >= n_points)
      throw std::invalid_argument("write_vtu: cell refers to a point that does not exist");

  std::vector<std::int64_t> offsets(n_cells);
  for (std::size_t c = 0; c < n_cells; ++c)
    offsets[c] = static_cast<std::int64_t>((c + 1) * grid.nodes_per_cell());
  const std::vector<std::uint8_t> types(n_cells, static_cast<std::uint8_t>(grid.cell_type));

  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n";
  arrays(out, "PointData", grid.point_data, n_points);
  arrays(out, "CellData", grid.cell_data, n_cells);
  out << "      <Points>\n";
  data_array(out, "Float64", "position [m]", 3, grid.points);
  out << "      </Points>\n      <Cells>\n";
  data_array(out, "Int64", "connectivity", 1, grid.connectivity);
  data_array(out, "Int64", "offsets", 1, offsets);
  data_array(out, "UInt8", "types", 1, types);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(target, out.str());
}

void write_pvtu(const std::filesystem::path& target, const VtuGrid& layout,
                const std::vector<std::string>& pieces)
{
  std::ostringstream out;
  const auto declare = [&](const char* tag, const std::vector<VtuArray>& list) {
    out << "    <" << tag << ">\n";
    for (const VtuArray& a : list)
      out << "      <PDataArray type=\"Float64\" Name=\"" << a.name << "\" NumberOfComponents=\""
          << a.components << "\"/>\n";
    out << "    </" << tag << ">\n";
  };
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n";
  declare("PPointData", layout.point_data);
  declare("PCellData", layout.cell_data);
  declare("PPoints", {{"position [m]", 3, {}}});
  for (const std::string& piece : pieces)
    out << "    <Piece Source=\"" << piece << "\"/>\n";
  out << "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(target, out.str());
}

} // namespace beltsim::output

#include "dem/walls/stl_reader.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace beltsim::dem {

namespace {

std::vector<std::array<Vec3, 3>> parse_binary(const std::string& bytes, double scale)
{
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::vector<std::array<Vec3, 3>> out(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    // Each record: normal (3 floats), three corners (9 floats), 2 attribute bytes.
    const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) {
        float f;
        std::memcpy(&f, rec + 4 * (3 * k + d), 4);
        out[t][k][d] = scale * f;
      }
  }
  return out;
}

std::vector<std::array<Vec3, 3>> parse_ascii(const std::string& text, double scale,
                                             const std::string& path)
{
  std::istringstream in(text);
  std::vector<std::array<Vec3, 3>> out;
  std::array<Vec3, 3> tri;
  int corner = 0;
  std::string word;
  while (in >> word) {
    if (word != "vertex")
      continue;
    Vec3 p;
    if (!(in >> p[0] >> p[1] >> p[2]))
      throw std::runtime_error("STL " + path + ": bad vertex line");
    tri[corner++] = scale * p;
    if (corner == 3) {
      out.push_back(tri);
      corner = 0;
    }
  }
  if (corner != 0 || out.empty())
    throw std::runtime_error("STL " + path + ": no complete facets");
  return out;
}

} // namespace

std::vector<std::array<Vec3, 3>> read_stl(const std::string& path, double scale)
{
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw std::runtime_error("cannot open STL file " + path);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n))
      return parse_binary(bytes, scale);
  }
  if (bytes.rfind("solid", 0) != 0)
    throw std::runtime_error("STL " + path + ": neither binary nor ASCII");
  return parse_ascii(bytes, scale, path);
}

} // namespace beltsim::dem

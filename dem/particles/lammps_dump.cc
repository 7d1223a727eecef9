#include "dem/particles/lammps_dump.h"

#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>

namespace beltsim::dem {

DumpError::DumpError(const std::string& file, std::size_t line, const std::string& expected)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         expected),
      line_(line)
{
}

namespace {

std::vector<std::string> split(const std::string& s)
{
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

template <class T>
std::optional<T> number(const std::string& s)
{
  T value{};
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (error != std::errc() || end != s.data() + s.size())
    return std::nullopt;
  return value;
}

class Reader
{
public:
  Reader(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  bool next(std::string& line)
  {
    if (!std::getline(in_, line))
      return false;
    ++line_;
    return true;
  }
  // The next line, which must exist.
  std::string require(const std::string& expected)
  {
    std::string line;
    if (!next(line))
      fail("end of file, expected " + expected);
    return line;
  }
  template <class T>
  T parse(const std::string& s, const std::string& what)
  {
    const auto v = number<T>(s);
    if (!v)
      fail("expected " + what + ", got '" + s + "'");
    return *v;
  }
  [[noreturn]] void fail(const std::string& expected) const
  {
    throw DumpError(name_, line_, expected);
  }

private:
  std::istream& in_;
  const std::string& name_;
  std::size_t line_ = 0;
};

// Column index of each quantity in the ATOMS header; -1 if absent.
struct Columns
{
  enum Field
  {
    id,
    type,
    x,
    y,
    z,
    radius,
    vx,
    vy,
    vz,
    count
  };
  static constexpr std::array<const char*, count> names{"id",     "type", "x",  "y", "z",
                                                        "radius", "vx",   "vy", "vz"};
  std::array<int, count> at{};
  std::size_t width = 0;
};

Columns read_columns(const std::vector<std::string>& header, Reader& r)
{
  Columns c;
  c.at.fill(-1);
  c.width = header.size() - 2; // after "ITEM:" "ATOMS"
  for (std::size_t k = 2; k < header.size(); ++k)
    for (int f = 0; f < Columns::count; ++f)
      if (header[k] == Columns::names[f])
        c.at[f] = static_cast<int>(k - 2);
  for (int f = Columns::id; f <= Columns::radius; ++f)
    if (c.at[f] < 0)
      r.fail(std::string("expected a column '") + Columns::names[f] +
             "' in the ATOMS header (id type x y z radius [vx vy vz])");
  const int nv = (c.at[Columns::vx] >= 0) + (c.at[Columns::vy] >= 0) + (c.at[Columns::vz] >= 0);
  if (nv != 0 && nv != 3)
    r.fail("expected all of vx vy vz or none in the ATOMS header");
  return c;
}

} // namespace

ParticleDump read_lammps_dump(std::istream& in, const std::string& name)
{
  Reader r(in, name);
  std::optional<ParticleDump> last;
  std::string line;
  while (r.next(line)) {
    if (split(line).empty())
      continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      r.fail("expected 'ITEM: TIMESTEP', got '" + line + "'");
    ParticleDump d;
    d.timestep = r.parse<long>(r.require("the time step"), "the time step (an integer)");
    if (r.require("'ITEM: NUMBER OF ATOMS'").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      r.fail("expected 'ITEM: NUMBER OF ATOMS'");
    const long n = r.parse<long>(r.require("the number of atoms"), "the number of atoms");
    if (n < 0)
      r.fail("expected a number of atoms >= 0");
    if (r.require("'ITEM: BOX BOUNDS'").rfind("ITEM: BOX BOUNDS", 0) != 0)
      r.fail("expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) {
      const auto bounds = split(r.require("three lines of box bounds"));
      if (bounds.size() < 2)
        r.fail("expected the lower and upper box bound of axis " + std::to_string(k));
      d.box_lower[k] = r.parse<double>(bounds[0], "a box bound");
      d.box_upper[k] = r.parse<double>(bounds[1], "a box bound");
    }
    const auto header = split(r.require("'ITEM: ATOMS ...'"));
    if (header.size() < 2 || header[0] != "ITEM:" || header[1] != "ATOMS")
      r.fail("expected 'ITEM: ATOMS' with the column names");
    const Columns c = read_columns(header, r);
    d.has_velocity = c.at[Columns::vx] >= 0;
    d.particles.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
      const auto v = split(r.require(std::to_string(n) + " atom lines, found " + std::to_string(i) +
                                     " (truncated?)"));
      if (v.size() != c.width)
        r.fail("expected " + std::to_string(c.width) + " values as in the ATOMS header, got " +
               std::to_string(v.size()));
      const auto col = [&](int f) { return v[static_cast<std::size_t>(c.at[f])]; };
      const auto real = [&](int f) {
        return r.parse<double>(col(f),
                               std::string("a number in column '") + Columns::names[f] + "'");
      };
      DumpParticle p;
      p.id = r.parse<long>(col(Columns::id), "an integer in column 'id'");
      p.type = r.parse<int>(col(Columns::type), "an integer in column 'type'");
      p.x = {real(Columns::x), real(Columns::y), real(Columns::z)};
      p.radius = real(Columns::radius);
      if (!(p.radius > 0.0))
        r.fail("expected a radius > 0, got '" + col(Columns::radius) + "'");
      if (d.has_velocity)
        p.v = {real(Columns::vx), real(Columns::vy), real(Columns::vz)};
      d.particles.push_back(p);
    }
    last = std::move(d);
  }
  if (!last)
    throw DumpError(name, 0, "expected a snapshot ('ITEM: TIMESTEP'), the file is empty");
  return *last;
}

ParticleDump read_lammps_dump(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw DumpError(path, 0, "cannot open the file");
  return read_lammps_dump(in, path);
}

} // namespace beltsim::dem

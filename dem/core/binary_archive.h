#pragma once
// The one binary format of restart files: plain values, vectors and strings in native byte
// order, each vector and string preceded by its length.  Sections carry a tag, so that a file of
// another scene fails with a message naming the part that differs instead of reading garbage.

#include <cstdint>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace beltsim::dem {

// Values written as their bytes: plain structs and fixed-size Eigen vectors (which are not
// trivially copyable by the letter of the standard, but are plain arrays of doubles).
template <class T>
inline constexpr bool archive_bytes_v =
    std::is_trivially_destructible_v<T> && !std::is_pointer_v<T> && std::is_standard_layout_v<T>;

class OutputArchive
{
public:
  explicit OutputArchive(std::ostream& out) : out_(out) {}

  template <class T>
  void put(const T& v)
  {
    static_assert(archive_bytes_v<T>, "write its fields one by one");
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v, std::size_t n)
  {
    static_assert(archive_bytes_v<T>, "write its fields one by one");
    put<std::uint64_t>(n);
    out_.write(reinterpret_cast<const char*>(v.data()),
               static_cast<std::streamsize>(n * sizeof(T)));
  }
  template <class T>
  void put_vector(const std::vector<T>& v)
  {
    put_vector(v, v.size());
  }
  void put_string(const std::string& s)
  {
    put<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void put_tag(const std::string& tag) { put_string(tag); }
  // The bytes `write` puts into an archive of their own, as one string: a reader can then skip
  // a part it has no use for (a sensor the continued run does not have).
  template <class F>
  void put_block(F&& write)
  {
    std::ostringstream block(std::ios::binary);
    OutputArchive a(block);
    write(a);
    put_string(block.str());
  }
  bool good() const { return static_cast<bool>(out_); }

private:
  std::ostream& out_;
};

class InputArchive
{
public:
  explicit InputArchive(std::istream& in) : in_(in) {}

  template <class T>
  T get()
  {
    static_assert(archive_bytes_v<T>, "read its fields one by one");
    T v;
    read(reinterpret_cast<char*>(&v), sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> get_vector()
  {
    std::vector<T> v(checked_length(sizeof(T)));
    read(reinterpret_cast<char*>(v.data()), v.size() * sizeof(T));
    return v;
  }
  // A vector that must have `expected` elements (a per-particle or per-vertex field).
  template <class T>
  void get_vector(std::vector<T>& v, std::size_t expected, const char* what)
  {
    if (get<std::uint64_t>() != expected)
      throw std::runtime_error(std::string("restart file does not match the scene: ") + what);
    v.resize(expected);
    read(reinterpret_cast<char*>(v.data()), expected * sizeof(T));
  }
  std::string get_string()
  {
    std::string s(checked_length(1), '\0');
    read(s.data(), s.size());
    return s;
  }
  // Passes over a string (a block another reader needs) without reading it into memory.
  void skip_string()
  {
    const std::size_t n = checked_length(1);
    in_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
    if (!in_)
      throw std::runtime_error("restart file truncated");
  }
  // Throws unless the next tag is `tag`.
  void expect_tag(const std::string& tag)
  {
    const std::string found = get_string();
    if (found != tag)
      throw std::runtime_error("restart file does not match the scene: expected '" + tag +
                               "', found '" + found + "'");
  }

private:
  void read(char* data, std::size_t bytes)
  {
    if (!in_.read(data, static_cast<std::streamsize>(bytes)))
      throw std::runtime_error("restart file truncated");
  }
  // A length read from the file, checked against what is left of it before anything is
  // allocated: a foreign file must fail cleanly, not ask for exabytes.
  std::size_t checked_length(std::size_t element_size)
  {
    const auto n = get<std::uint64_t>();
    const auto here = in_.tellg();
    in_.seekg(0, std::ios::end);
    const auto end = in_.tellg();
    in_.seekg(here);
    if (here >= 0 && end >= here && n > static_cast<std::uint64_t>(end - here) / element_size)
      throw std::runtime_error("restart file truncated");
    return static_cast<std::size_t>(n);
  }

  std::istream& in_;
};

} // namespace beltsim::dem

#pragma once
// Test-side reading of what output/vtu_file.cc writes: the DataArray of a given name, decoded.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace beltsim::output::test {

inline std::string read_text(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<unsigned char> decode_base64(const std::string& text)
{
  std::vector<unsigned char> out;
  unsigned v = 0;
  int bits = 0;
  for (char ch : text) {
    int d;
    if (ch >= 'A' && ch <= 'Z')
      d = ch - 'A';
    else if (ch >= 'a' && ch <= 'z')
      d = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9')
      d = ch - '0' + 52;
    else if (ch == '+')
      d = 62;
    else if (ch == '/')
      d = 63;
    else
      continue; // padding and white space
    v = v << 6 | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>(v >> bits & 0xff));
    }
  }
  return out;
}

// The values of DataArray `name`; checks the UInt64 byte-count header against the payload.
template <class T>
std::vector<T> data_array(const std::string& vtu, const std::string& name)
{
  const auto at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos)
    throw std::runtime_error("no DataArray " + name);
  const auto begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
  const std::vector<unsigned char> bytes = decode_base64(vtu.substr(begin, end - begin));
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), sizeof n);
  if (n != bytes.size() - sizeof n || n % sizeof(T) != 0)
    throw std::runtime_error("DataArray " + name + ": byte count does not match its data");
  std::vector<T> values(n / sizeof(T));
  std::memcpy(values.data(), bytes.data() + sizeof n, n);
  return values;
}

} // namespace beltsim::output::test

#include "recordings/pad_names.h"

#include <stdexcept>

namespace beltsim::recordings {

std::optional<std::string> canonical_pad_name(std::string_view name)
{
  std::string n;
  for (const char c : name)
    n += c == '_' ? ' ' : (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  for (const std::string_view pad : rig_pad_names)
    if (n == pad)
      return std::string(pad);
  return std::nullopt;
}

std::string require_pad_name(std::string_view name)
{
  if (auto pad = canonical_pad_name(name))
    return *pad;
  std::string valid;
  for (const std::string_view pad : rig_pad_names)
    valid += (valid.empty() ? "'" : ", '") + std::string(pad) + "'";
  throw std::invalid_argument("unknown pad '" + std::string(name) + "' (expected " + valid + ")");
}

std::vector<std::string> pad_sides(std::string_view pad)
{
  if (pad == "bottom" || pad == "top")
    return {"left " + std::string(pad), "right " + std::string(pad)};
  return {std::string(pad)};
}

std::string pad_file_key(std::string_view pad)
{
  std::string key(pad);
  for (char& c : key)
    if (c == ' ')
      c = '_';
  return key;
}

} // namespace beltsim::recordings

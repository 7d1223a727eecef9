#include "recordings/csv_recording_reader.h"

#include "recordings/pad_names.h"
#include "recordings/recording_error.h"
#include "recordings/text.h"
#include "recordings/units.h"

#include <stdexcept>

namespace beltsim::recordings {

namespace {

struct Column
{
  std::string name; // as written, without the unit
  std::string unit;
};

/// "left_bottom_Pa", "left bottom [kPa]" or "time (ms)"; an empty unit if
/// there is none.
Column split_header(std::string_view field)
{
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const std::size_t a = field.find(open);
    if (a != std::string_view::npos && field.ends_with(close))
      return {std::string(trim(field.substr(0, a))),
              std::string(trim(field.substr(a + 1, field.size() - a - 2)))};
  }
  const std::size_t underscore = field.rfind('_');
  if (underscore == std::string_view::npos)
    return {std::string(field), {}};
  return {std::string(field.substr(0, underscore)), std::string(field.substr(underscore + 1))};
}

bool is_time(std::string_view name)
{
  std::string n;
  for (const char c : name)
    n += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return n == "time";
}

} // namespace

std::vector<PadRecording> parse_csv_recording(std::string_view text, const std::string& source)
{
  const std::vector<std::string_view> lines = split_lines(text);
  std::size_t i = 0;
  while (i < lines.size() && trim(lines[i]).empty())
    ++i;
  if (i == lines.size())
    throw RecordingError(source, lines.size(),
                         "expected a header row 'time_s,<pad>_Pa,...', found the end of file");
  const std::size_t header_line = i + 1;
  const std::vector<std::string_view> header = split_fields(lines[i]);
  const auto fail_header = [&](const std::string& expected) {
    throw RecordingError(source, header_line, expected);
  };
  if (header.size() < 2)
    fail_header("expected a time column and at least one pad column in the header");

  const auto unit_factor = [&](std::size_t c, double (*to_si)(std::string_view)) {
    const Column col = split_header(header[c]);
    if (col.unit.empty())
      fail_header("expected a unit in the header of column " + std::to_string(c + 1) + " ('" +
                  std::string(header[c]) + "'), as in 'time_s' or 'left bottom [kPa]'");
    try {
      return to_si(col.unit);
    } catch (const UnknownUnit& e) {
      throw RecordingError(source, header_line,
                           "expected a known unit in column " + std::to_string(c + 1) + ": " +
                               e.what());
    }
  };

  if (const Column time = split_header(header[0]); !is_time(time.name))
    fail_header("expected 'time' as the first column, found '" + std::string(header[0]) + "'");
  const double to_s = unit_factor(0, time_to_s);
  std::vector<PadRecording> pads(header.size() - 1);
  std::vector<double> to_Pa(pads.size());
  for (std::size_t c = 1; c < header.size(); ++c) {
    const Column col = split_header(header[c]);
    std::string pad;
    try {
      pad = require_pad_name(col.name);
    } catch (const std::invalid_argument& e) {
      fail_header("expected a rig pad name in column " + std::to_string(c + 1) + ": " + e.what());
    }
    for (std::size_t d = 0; d + 1 < c; ++d)
      if (pads[d].pad == pad)
        fail_header("expected each pad once, found '" + pad + "' again in column " +
                    std::to_string(c + 1));
    pads[c - 1].pad = pad;
    pads[c - 1].source = source;
    to_Pa[c - 1] = unit_factor(c, pressure_to_Pa);
  }

  for (++i; i < lines.size(); ++i) {
    if (trim(lines[i]).empty())
      continue;
    const std::size_t number = i + 1;
    const std::vector<std::string_view> fields = split_fields(lines[i]);
    if (fields.size() != header.size())
      throw RecordingError(source, number,
                           "expected " + std::to_string(header.size()) +
                               " comma-separated values as in the header, found " +
                               std::to_string(fields.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const auto x = parse_number(fields[c]);
      if (!x)
        throw RecordingError(source, number,
                             "expected a number in column " + std::to_string(c + 1) + ", found '" +
                                 std::string(fields[c].substr(0, 40)) + "'");
      row.push_back(*x);
    }
    const double t = row[0] * to_s;
    if (!pads[0].time.empty() && !(t > pads[0].time.back()))
      throw RecordingError(source, number,
                           "expected a time above the previous row's, found " +
                               std::string(fields[0]));
    for (std::size_t p = 0; p < pads.size(); ++p) {
      pads[p].time.push_back(t);
      pads[p].pressure.push_back(row[p + 1] * to_Pa[p]);
    }
  }
  if (pads[0].time.empty())
    throw RecordingError(source, lines.size(), "expected at least one row of samples");
  return pads;
}

std::vector<PadRecording> read_csv_recording(const std::filesystem::path& file)
{
  return parse_csv_recording(read_text_file(file), file.string());
}

} // namespace beltsim::recordings

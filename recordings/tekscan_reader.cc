#include "recordings/tekscan_reader.h"

#include "recordings/pad_names.h"
#include "recordings/recording_error.h"
#include "recordings/text.h"
#include "recordings/units.h"

#include <algorithm>
#include <charconv>
#include <map>

namespace beltsim::recordings {

namespace {

// Far beyond any TekScan sensor (the largest have a few thousand sensels); a
// bound keeps a corrupt header from asking for absurd loops.
constexpr long long max_rows_or_cols = 4096;

struct HeaderValue
{
  std::string_view text; // everything after the key, trimmed (opaque: may be cp1252)
  std::size_t line;
};

class Parser
{
public:
  Parser(std::string_view text, const std::string& source)
      : source_(source), lines_(split_lines(text))
  {
  }

  PadRecording parse(const std::string& pad);

private:
  [[noreturn]] void fail(std::size_t line, const std::string& expected) const
  {
    throw RecordingError(source_, line, expected);
  }

  std::size_t read_header(); // returns the index of the line after ASCII_DATA
  const HeaderValue& required(const std::string& key) const;
  long long integer(const std::string& key, long long min, long long max) const;
  double number(const HeaderValue& v, const std::string& key) const;
  /// "0.127 cm": the number times the unit's factor.
  double quantity(const std::string& key, double (*to_si)(std::string_view)) const;
  void read_frames(std::size_t first_line, PadRecording& r);

  std::string source_;
  std::vector<std::string_view> lines_;
  std::map<std::string, HeaderValue, std::less<>> header_;
};

std::size_t Parser::read_header()
{
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const std::string_view line = trim(lines_[i]);
    if (line.empty())
      continue;
    const std::size_t space = line.find_first_of(" \t");
    const std::string_view key = line.substr(0, space);
    if (key == "ASCII_DATA")
      return i + 1;
    // The first occurrence counts; exports do not repeat keys.
    header_.try_emplace(
        std::string(key),
        HeaderValue{space == std::string_view::npos ? std::string_view{} : trim(line.substr(space)),
                    i + 1});
  }
  fail(lines_.size(), "expected an 'ASCII_DATA @@' line after the header, found the end of file");
}

const HeaderValue& Parser::required(const std::string& key) const
{
  const auto it = header_.find(key);
  if (it == header_.end())
    fail(0, "expected the header key " + key);
  return it->second;
}

double Parser::number(const HeaderValue& v, const std::string& key) const
{
  const auto x = parse_number(v.text);
  if (!x)
    fail(v.line, "expected a number after " + key + ", found '" + std::string(v.text) + "'");
  return *x;
}

long long Parser::integer(const std::string& key, long long min, long long max) const
{
  const HeaderValue& v = required(key);
  long long n = 0;
  const auto [end, error] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), n);
  if (v.text.empty() || error != std::errc() || end != v.text.data() + v.text.size() || n < min ||
      n > max)
    fail(v.line, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "] after " + key + ", found '" + std::string(v.text) + "'");
  return n;
}

double Parser::quantity(const std::string& key, double (*to_si)(std::string_view)) const
{
  const HeaderValue& v = required(key);
  const std::size_t space = v.text.find_first_of(" \t");
  if (space == std::string_view::npos)
    fail(v.line,
         "expected a value and a unit after " + key + ", found '" + std::string(v.text) + "'");
  const double x = number(HeaderValue{v.text.substr(0, space), v.line}, key);
  try {
    return x * to_si(trim(v.text.substr(space)));
  } catch (const UnknownUnit& e) {
    fail(v.line, std::string("expected a known unit after ") + key + ": " + e.what());
  }
}

PadRecording Parser::parse(const std::string& pad)
{
  const std::size_t data = read_header();
  PadRecording r;
  r.pad = require_pad_name(pad);
  r.source = source_;
  SensorInfo& s = r.sensor.emplace();
  s.rows = static_cast<std::size_t>(integer("ROWS", 1, max_rows_or_cols));
  s.cols = static_cast<std::size_t>(integer("COLS", 1, max_rows_or_cols));
  const auto if_present = [&](const std::string& key, auto read) -> std::optional<double> {
    if (!header_.contains(key))
      return std::nullopt;
    return read(key);
  };
  s.row_spacing = if_present("ROW_SPACING", [&](auto& k) { return quantity(k, length_to_m); });
  s.col_spacing = if_present("COL_SPACING", [&](auto& k) { return quantity(k, length_to_m); });
  s.sensel_area = if_present("SENSEL_AREA", [&](auto& k) { return quantity(k, area_to_m2); });
  s.noise_threshold =
      if_present("NOISE_THRESHOLD", [&](auto& k) { return number(required(k), k); });

  const HeaderValue& units = required("UNITS");
  double to_Pa = 0.0;
  try {
    to_Pa = pressure_to_Pa(units.text);
  } catch (const UnknownUnit& e) {
    fail(units.line, std::string("expected a pressure unit after UNITS: ") + e.what());
  }
  // The saturation pressure is a bare number in the pressure unit of the data.
  s.saturation_pressure =
      if_present("SATURATION_PRESSURE", [&](auto& k) { return to_Pa * number(required(k), k); });
  const double dt = number(required("SECONDS_PER_FRAME"), "SECONDS_PER_FRAME");
  if (!(dt > 0.0))
    fail(required("SECONDS_PER_FRAME").line, "expected SECONDS_PER_FRAME > 0");

  read_frames(data, r);
  for (double& p : r.pressure)
    p *= to_Pa;
  for (double& t : r.time)
    t = (t - static_cast<double>(s.first_frame)) * dt;
  return r;
}

// Frames must come in increasing order; a gap (a dropped frame) is kept as a
// gap in time, since time is the frame number times SECONDS_PER_FRAME.
void Parser::read_frames(std::size_t first_line, PadRecording& r)
{
  SensorInfo& s = *r.sensor;
  long long frame = 0;  // the number of the open frame
  std::size_t rows = 0; // its rows read so far
  std::size_t frame_line = 0;
  bool open = false;
  double sum = 0.0;
  std::size_t live = 0;

  const auto close = [&](std::size_t line, const char* found) {
    if (rows != s.rows)
      fail(line, "expected " + std::to_string(s.rows) + " rows in frame " + std::to_string(frame) +
                     " (from line " + std::to_string(frame_line) + "), found " +
                     std::to_string(rows) + " and " + found);
    if (live == 0)
      fail(frame_line, "expected at least one live sensel in frame " + std::to_string(frame) +
                           ", found only blank ones");
    r.time.push_back(static_cast<double>(frame));
    r.pressure.push_back(sum / static_cast<double>(live));
    open = false;
  };

  std::size_t i = first_line;
  for (; i < lines_.size(); ++i) {
    const std::string_view line = trim(lines_[i]);
    const std::size_t number = i + 1;
    if (line.empty())
      continue;
    if (line.starts_with("@@"))
      break; // the end of the data
    if (line.starts_with("Frame")) {
      if (open)
        close(number, "a new frame");
      std::string_view n = trim(line.substr(5));
      if (n.ends_with(','))
        n = trim(n.substr(0, n.size() - 1));
      long long next = 0;
      const auto [end, error] = std::from_chars(n.data(), n.data() + n.size(), next);
      if (n.empty() || error != std::errc() || end != n.data() + n.size())
        fail(number, "expected 'Frame N' with an integer N, found '" + std::string(line) + "'");
      if (r.time.empty())
        s.first_frame = next;
      else if (next <= frame)
        fail(number, "expected a frame number above " + std::to_string(frame) + ", found " +
                         std::to_string(next) + " (frames must be in increasing order)");
      frame = next;
      frame_line = number;
      open = true;
      rows = 0;
      sum = 0.0;
      live = 0;
      continue;
    }
    if (!open)
      fail(number, "expected 'Frame N' before sensel rows, found '" +
                       std::string(line.substr(0, 40)) + "'");
    const std::vector<std::string_view> fields = split_fields(line);
    ++rows;
    if (rows > s.rows)
      fail(number, "expected 'Frame N' or '@@' after " + std::to_string(s.rows) +
                       " rows of frame " + std::to_string(frame) + ", found another row");
    if (fields.size() != s.cols)
      fail(number, "expected " + std::to_string(s.cols) + " comma-separated values in row " +
                       std::to_string(rows) + " of frame " + std::to_string(frame) + ", found " +
                       std::to_string(fields.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (fields[c] == "B") {
        ++s.blank_sensels;
        continue;
      }
      const auto p = parse_number(fields[c]);
      if (!p)
        fail(number, "expected a number or B in column " + std::to_string(c + 1) + " of row " +
                         std::to_string(rows) + " of frame " + std::to_string(frame) + ", found '" +
                         std::string(fields[c].substr(0, 40)) + "'");
      sum += *p;
      ++live;
    }
  }
  if (open)
    close(std::min(i + 1, lines_.size()), i < lines_.size() ? "'@@'" : "the end of file");
  if (r.time.empty())
    fail(std::min(i + 1, lines_.size()), "expected at least one 'Frame N' block after ASCII_DATA");
}

} // namespace

PadRecording parse_tekscan(std::string_view text, const std::string& source, const std::string& pad)
{
  return Parser(text, source).parse(pad);
}

PadRecording read_tekscan(const std::filesystem::path& file, const std::string& pad)
{
  return parse_tekscan(read_text_file(file), file.string(), pad);
}

} // namespace beltsim::recordings

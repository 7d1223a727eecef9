#include "app/parameters/rig_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "app/parameters/fill_parameters.h"

#include <filesystem>
#include <stdexcept>

namespace beltsim::app {

// Defaults: the paper's rig (Section 3, Figs 4 and 5) and the LIGGGHTS cross-check.
void RigParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  prm.enter_subsection("rig");
  declare_quantity(prm, "length", "0.065", Double(1e-3, 10), "m",
                   "Distance between the end walls along the conveyor (the period if periodic).");
  prm.declare_entry("boundary", "end walls", dealii::Patterns::Selection("end walls|periodic"),
                    "End walls with their own friction (material/end wall friction), or a "
                    "periodic boundary along the conveyor.");
  prm.declare_entry("motion", "drive", dealii::Patterns::Selection("drive|table"),
                    "drive: beta = beta0 + asin(s/r_a), s = stroke/2 sin(2 pi f t); table: the "
                    "angle table.");
  declare_quantity(prm, "frequency", "2.5", Double(1e-3, 100), "Hz", "Drive frequency f.");
  declare_quantity(prm, "stroke", "0.012", Double(0, 1), "m",
                   "Peak-to-peak stroke of the oscillating plate.");
  declare_quantity(prm, "lever arm", "0.19", Double(1e-3, 10), "m",
                   "Distance r_a from the hinge to the turnbuckle; must exceed half the stroke.");
  prm.declare_entry("angle table", "", dealii::Patterns::Anything(),
                    "[s, deg] CSV of time and side angle (one cycle, repeated), for motion = "
                    "table; a path relative to the working directory.");
  prm.leave_subsection();

  FillParameters::declare(prm);

  prm.enter_subsection("measurement");
  declare_quantity(prm, "cycles", "10", Integer(1, 100000), "-", "Oscillation cycles to run.");
  declare_quantity(prm, "discarded cycles", "1", Integer(0, 100000), "-",
                   "First cycles left out of every average.");
  declare_quantity(prm, "profile bin width", "0.01", Double(1e-4, 1), "m",
                   "Load profile bins along each side from the junction.");
  declare_quantity(prm, "closed phase", "0.25", Double(0, 1), "cycle",
                   "Cycle phase of the closed (steepest) state, centre of its window.");
  declare_quantity(prm, "open phase", "0.75", Double(0, 1), "cycle",
                   "Cycle phase of the open (flattest) state, centre of its window.");
  declare_quantity(prm, "phase half width", "0.05", Double(0.001, 0.25), "cycle",
                   "Half width of the open and closed phase windows.");
  declare_quantity(prm, "bottom pad start", "0.005", Double(0, 10), "m",
                   "Lower edge of the bottom pad from the junction.");
  declare_quantity(prm, "top pad start", "0.065", Double(0, 10), "m",
                   "Lower edge of the top pad from the junction.");
  declare_quantity(prm, "pad sample interval", "0.001", Double(1e-6, 1), "s",
                   "Pads record the mean pressure over intervals of this length.");
  prm.leave_subsection();

  prm.enter_subsection("restart");
  prm.declare_entry("file", "", dealii::Patterns::Anything(),
                    "A restart.bin of an earlier run of the same case to continue from, up to "
                    "measurement/cycles in all; empty: a fresh run.  Every run writes restart.bin "
                    "when it ends or is interrupted after the fill.  On the rank count that wrote "
                    "it the run continues bit-identically, on any other with the same physics.");
  declare_quantity(prm, "checkpoint interval", "0", Integer(0, 100000), "cycle",
                   "Also write restart.bin after every so many cycles; 0: only at the end.");
  prm.leave_subsection();
}

void RigParameters::parse(dealii::ParameterHandler& prm, const trough::TroughSection& trough,
                          double pad_size)
{
  rig::RigGeometry& g = settings.geometry;
  g.trough = trough;
  drive.mean_angle = trough.wing_angle;
  prm.enter_subsection("rig");
  g.trough.length = prm.get_double("length");
  g.periodic = prm.get("boundary") == "periodic";
  drive.frequency = prm.get_double("frequency");
  drive.stroke = prm.get_double("stroke");
  drive.lever_arm = prm.get_double("lever arm");
  angle_table = prm.get("motion") == "table" ? prm.get("angle table") : "";
  const bool table = prm.get("motion") == "table";
  prm.leave_subsection();

  settings.fill = FillParameters::parse(prm);

  rig::MeasurementSettings& m = settings.measurement;
  prm.enter_subsection("measurement");
  m.cycles = prm.get_integer("cycles");
  m.discarded_cycles = prm.get_integer("discarded cycles");
  m.bin_width = prm.get_double("profile bin width");
  m.closed_phase = prm.get_double("closed phase");
  m.open_phase = prm.get_double("open phase");
  m.phase_half_width = prm.get_double("phase half width");
  settings.pads.size = pad_size;
  settings.pads.bottom_start = prm.get_double("bottom pad start");
  settings.pads.top_start = prm.get_double("top pad start");
  settings.pads.sample_interval = prm.get_double("pad sample interval");
  prm.leave_subsection();

  prm.enter_subsection("restart");
  restart_file = prm.get("file");
  checkpoint_cycles = prm.get_integer("checkpoint interval");
  prm.leave_subsection();
  if (!restart_file.empty() && !std::filesystem::is_regular_file(restart_file))
    throw InputError("restart/file: no such file '" + restart_file + "'");

  if (m.discarded_cycles >= m.cycles)
    throw InputError("measurement/discarded cycles (" + std::to_string(m.discarded_cycles) +
                     ") must be below measurement/cycles (" + std::to_string(m.cycles) + ")");
  if (table && angle_table.empty())
    throw InputError("rig/angle table: needs a CSV file when rig/motion = table");
  for (double start : {settings.pads.bottom_start, settings.pads.top_start})
    if (start + pad_size > g.trough.wing_length)
      throw InputError("measurement/bottom pad start, top pad start: a pad of pads/length " +
                       std::to_string(pad_size) + " m must end within trough/wing length");
  if (!(pad_size <= g.trough.length))
    throw InputError("pads/length must not exceed rig/length");
  try {
    g.validate();
    make_motion(); // checks the drive or reads the table now, before anything is written
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

std::unique_ptr<rig::SideAngle> RigParameters::make_motion() const
{
  if (!angle_table.empty())
    return rig::read_side_angle_table(angle_table);
  return std::make_unique<rig::DriveSideAngle>(drive);
}

} // namespace beltsim::app

#include "simulation/RunParameters.hpp"

#include "inundation/InundationMaps.hpp"

#include <limits>

#include "input/ParameterSpec.hpp"

namespace nami {

void declareRunParameters(Teuchos::ParameterList& valid, int dim)
{
  const double inf = std::numeric_limits<double>::infinity();
  auto& physics = addSublist(valid, "Physics", "Body force and fluid properties");
  Teuchos::Array<double> gravity(dim, 0.0);
  gravity[dim - 1] = -9.81;
  addPoint(physics, "Gravity", gravity, dim, "Gravitational acceleration g (m/s^2); the last axis points up");
  addNumber(physics, "Kinematic Viscosity", 1e-6, 0.0, 1e3, "nu (m^2/s); 0 builds no viscosity operator. Water: 1e-6");
  addEnum(physics, "Turbulence Model", "None", {"None", "Smagorinsky"},
          "None: laminar viscosity only; Smagorinsky: the sub-particle-scale eddy viscosity nu_t = (C_s dx)^2 |S| "
          "of ISPH's LES closure (Gotoh et al. 2001), added to nu in the viscous term (doc/theory.md)");
  addNumber(physics, "Smagorinsky Constant", 0.12, 1e-3, 1.0,
            "C_s of the Smagorinsky model (Turbulence Model = Smagorinsky); 0.1-0.2 in the SPH literature");
  addEnum(physics, "Particle Shifting", "None", {"None", "Fickian"},
          "None: particles move with the flow only; Fickian: after each step fluid particles are shifted against "
          "the concentration gradient, dr = -A h U dt grad C (Xu et al. 2009, Lind et al. 2012), at most 0.2 dx, "
          "and velocity and pressure follow by a Taylor term; free-surface particles are not shifted, near-surface "
          "ones as Shifting Near Surface says (doc/theory.md)");
  addNumber(physics, "Shifting Coefficient", 2.0, 0.1, 10.0,
            "A of the shift's diffusion coefficient D = A h U dt (Particle Shifting = Fickian); 1-6 in Skillen et "
            "al. (2013)");
  addEnum(physics, "Shifting Speed", "Fastest", {"Fastest", "Particle"},
          "U of D = A h U dt: Fastest: the fastest fluid particle's speed of the step, one D for all (Xu et al. "
          "2009); Particle: each particle's own |u| (Skillen et al. 2013), which vanishes at stagnation points, "
          "where the Taylor-Green vortex then still blows up (doc/theory.md)");
  addEnum(physics, "Shifting Near Surface", "None", {"None", "Tangential"},
          "The shift of a fluid particle with a free-surface particle in its support: None: not shifted, so that "
          "only particles with a full support move (a thin film or a shoreline does not creep); Tangential: along "
          "the surface only (Lind et al. 2012), which moves a shoreline up a dry beach (doc/theory.md)");

  auto& time = addSublist(valid, "Time", "Time span and time-step rule");
  addNumber(time, "End Time", 1.0, 0.0, inf, "Simulated time at which the run stops (s)");
  addNumber(time, "CFL Number", 0.1, 1e-6, 10.0,
            "dt <= CFL h / U with U the larger of the fastest particle and the Reference Velocity; for EISPH the "
            "effective Mach number is about 2 CFL (doc/theory.md)");
  addNumber(time, "Reference Velocity", 0.0, 0.0, inf,
            "U floor of the CFL rule (m/s); 0 = sqrt(2 g H) with H the initial fluid height");
  addNumber(time, "Viscous Number", 0.125, 1e-6, 10.0, "dt <= number * h^2 / nu");
  addNumber(time, "Force Number", 0.25, 1e-6, 10.0, "dt <= number * sqrt(h / |g|)");
  addNumber(time, "Fixed Time Step", 0.0, 0.0, inf, "A constant dt (s) instead of the rules above; 0 = off");
  addInteger(time, "Maximum Steps", 0, 0, std::numeric_limits<int>::max(), "Stop after this many steps; 0 = no limit");

  auto& stability = addSublist(valid, "Stability", "Blow-up detection: the run stops with a report and a snapshot");
  addNumber(stability, "Maximum Speed Ratio", 20.0, 1.0, inf,
            "A particle faster than this times the Reference Velocity is a blow-up");
  addNumber(stability, "Maximum Density Ratio", 1.5, 1.0, inf,
            "A fluid particle denser than this times rho0 is a blow-up (density collapse of the projection)");
  addNumber(stability, "Lost Fluid Warning", 0.005, 0.0, 1.0,
            "A run whose fluid particles that left the domain exceed this fraction of the fluid at its start "
            "warns in the log (once) and in the summary ('fluid lost fraction'); 0 = warn at the first");
  addEnum(stability, "Guard", "Limit", {"Limit", "Warn", "Off"},
          "Limit: an EISPH density relaxation above the long-wave limit (pi h / 2 H)^2 / 4 is lowered to half of "
          "it, and time-step settings outside the region the stability maps found stable are warned about; "
          "Warn: only warnings; Off: neither (doc/theory.md)");

  auto& probes =
      addSublist(valid, "Probes", "Pressure sensors, water-level and tsunami gauges and run-up, written as CSV series");
  addNumber(probes, "Sample Interval", 0.001, 1e-9, inf, "Time between samples (s): a fixed rate");
  addNumber(probes, "Reference Height", 0.0, 0.0, inf,
            "H of the non-dimensional columns t sqrt(g/H), p/(rho g H), h/H (m); 0 = initial fluid height");
  auto& sensors = addSublist(probes, "Pressure Sensors", "Wall pressure sensors");
  sensors.set("Names", Teuchos::Array<std::string>(), "One name per sensor");
  sensors.set("Positions", Teuchos::Array<double>(), "Sensor centres on the wall, Dimension numbers each (m)");
  sensors.set("Normals", Teuchos::Array<double>(), "Inward wall normals, Dimension numbers each");
  addNumber(sensors, "Offset", 1.0, 0.0, 100.0,
            "The sensor reads the fluid this many particle spacings inside the wall along its normal");
  auto& gauges = addSublist(probes, "Water Level Gauges", "Vertical lines where the water level is measured");
  gauges.set("Names", Teuchos::Array<std::string>(), "One name per gauge");
  gauges.set("Positions", Teuchos::Array<double>(), "Horizontal positions, Dimension - 1 numbers each (m)");
  addNumber(gauges, "Bottom", 0.0, -inf, inf, "Floor height; levels are measured from it (m)");
  addNumber(gauges, "Top", 1.0, -inf, inf, "Top of the measured line (m)");

  auto& tsunami = addSublist(probes, "Tsunami Gauges",
                             "Gauges over a bed that need not be flat (tsunami_gauges.csv): the surface elevation eta "
                             "above the Still Water Level, the depth above the local bed (the top of the wall "
                             "particles in the gauge's column) and the depth-averaged horizontal velocity");
  tsunami.set("Names", Teuchos::Array<std::string>(), "One name per gauge");
  tsunami.set("Positions", Teuchos::Array<double>(), "Horizontal positions, Dimension - 1 numbers each (m)");
  addNumber(tsunami, "Still Water Level", 0.0, -inf, inf,
            "Height of the still-water surface; eta is measured from it (m)");
  addNumber(tsunami, "Bottom", 0.0, -inf, inf, "The bed where a gauge's column holds no wall particle (m)");
  addNumber(tsunami, "Top", 1.0, -inf, inf, "Top of the measured line; wall particles above it are not the bed (m)");
  auto& runUp = addSublist(probes, "Run-up",
                           "The highest elevation reached by water in contact with the bed, and the shoreline there "
                           "(runup.csv; the maximum in summary.json): along axis 0 in 2D, along transects in 3D. A "
                           "fluid particle counts when a wall particle lies within 1.5 dx and at least 2 fluid "
                           "particles within 2.5 dx, so that droplets do not (doc/theory.md)");
  addBool(runUp, "Enabled", false, "Whether the run measures run-up");
  runUp.set("Transect Names", Teuchos::Array<std::string>(), "3D only: one name per transect");
  runUp.set("Transect Points", Teuchos::Array<double>(),
            "3D only: x0, y0, x1, y1 per transect, the horizontal segment from the sea to the shore (m)");
  addNumber(runUp, "Half Width", 0.05, 1e-9, inf,
            "3D only: particles within this horizontal distance of a transect's segment count for it (m)");
  auto& forces = addSublist(
      probes, "Building Forces",
      "Force and moment on each building of a terrain scene and on a Tank's obstacle (building_forces.csv; peaks in "
      "summary.json): the reaction to the pressure and viscous pair forces its wall and dummy "
      "particles exert on the fluid (doc/theory.md, Buildings)");
  addBool(forces, "Enabled", true, "Whether a run with buildings records their forces");

  auto& run = addSublist(valid, "Run", "What the run may use, checked before anything is built");
  addNumber(run, "Memory Limit", 0.0, 0.0, inf,
            "GiB per MPI rank the run may use; a deck whose estimate (particles by kind from the scene, bytes per "
            "particle of the scheme, start-up footprint: `nami DECK --dry-run` prints it) exceeds it is refused. "
            "0 = what the node has: MemAvailable shared by the ranks on the node");
  run.set("Scheme Libraries", Teuchos::Array<std::string>(),
          "Shared libraries loaded before the deck is checked, each registering schemes that Scheme/Name may then "
          "name (doc/extending.md); a path with a '/' is taken from the working directory, a bare name is searched "
          "as dlopen does (LD_LIBRARY_PATH, the run path)");

  auto& output = addSublist(valid, "Output", "Where and how often results are written");
  addString(output, "Directory", "nami_output", "Folder for snapshots, series, checkpoints and the run log");
  addNumber(output, "Snapshot Interval", 0.05, 0.0, inf,
            "Simulated time between HDF5 snapshots (s), indexed by an XDMF file for ParaView; 0 = none");
  Teuchos::Array<std::string> snapshotFields;
  for (const char* f : {"velocity", "pressure", "density", "kind"}) snapshotFields.push_back(f);
  output.set("Snapshot Fields", snapshotFields, "Fields in each snapshot (position is always written)");
  addEnum(output, "Snapshot Precision", "Double", {"Double", "Single"},
          "Storage of the snapshots' position and fields: 8-byte doubles, or 4-byte floats (about seven digits, "
          "half the bytes; the particle IDs stay 8-byte integers). Checkpoints are always double");
  addInteger(output, "Checkpoint Interval", 0, 0, std::numeric_limits<int>::max(),
             "Steps between checkpoints (restart files); 0 = none");
  addInteger(output, "Progress Interval", 200, 1, std::numeric_limits<int>::max(),
             "Steps between progress lines on rank 0");
  declareInundationMapParameters(output, dim);
}

}  // namespace nami

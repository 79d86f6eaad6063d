#include "optimization/gait/trajectory_io.h"
#include "optimization/gait/gait_trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_file.h"

namespace t2m::optimization {
namespace {
constexpr const char* kMagic = "# tac2motion gait trajectory v1";
constexpr int kFixedColumns = 4 + sim::kNumFingers;  // knot,time,phase,lid,...
// The gait a trajectory was optimized with, rebuilt from its knots (the
// file keeps each knot's phase and holding fingers): phase i lasts as many
// knots as carry its index, so resolving it on the same K gives the same
// knots, and the MPC can re-solve from a file `gait` wrote. Empty when the
// phase indices are not consecutive runs from 0 (a hand-edited file).
GaitSchedule ScheduleFromKnots(const std::string& name,
                               const KnotSchedule& knots) {
  GaitSchedule gait;
  gait.name = name;
  for (size_t k = 0; k < knots.phase.size(); ++k) {
    const int p = knots.phase[k];
    if (p == static_cast<int>(gait.phases.size()) - 1) {
      if (gait.phases.back().contact != knots.contact[k]) return {};
      gait.phases.back().duration += 1;
    } else if (p == static_cast<int>(gait.phases.size())) {
      GaitPhase phase;
      phase.name = "phase " + std::to_string(p);
      phase.contact = knots.contact[k];
      gait.phases.push_back(phase);
    } else {
      return {};
    }
  }
  int fewest = sim::kNumFingers;
  for (const GaitPhase& phase : gait.phases) {
    int holding = 0;
    for (bool c : phase.contact) holding += c;
    fewest = std::min(fewest, holding);
  }
  gait.min_holding = std::min(gait.min_holding, fewest);
  return gait;
}

}  // namespace

std::string FormatTrajectoryCsv(const GaitTrajectory& g) {
  std::ostringstream out;
  out.precision(10);
  out << kMagic << "\n# lid_shape=" << g.lid_shape
      << " lid_radius=" << g.lid_radius << " period=" << g.params.period
      << " rotation=" << g.rotation << " knots=" << g.knots()
      << " squeeze=" << g.params.squeeze << " gait=" << g.gait.name << "\n";
  out << "knot,time,phase,lid_angle";
  for (int f = 0; f < sim::kNumFingers; ++f)
    out << ",contact_" << sim::FingerCode(static_cast<sim::Finger>(f));
  for (const auto& joint : sim::kHandJoints) out << "," << joint.name;
  out << "\n";
  for (int k = 0; k < g.knots(); ++k) {
    out << k << "," << k * g.dt() << ","
        << (k < static_cast<int>(g.schedule.phase.size()) ? g.schedule.phase[k]
                                                          : 0)
        << "," << g.lid_angle[k];
    for (int f = 0; f < sim::kNumFingers; ++f)
      out << "," << (g.schedule.contact.empty() ? 0 : g.schedule.contact[k][f]);
    for (double q : g.q[k]) out << "," << q;
    out << "\n";
  }
  return out.str();
}

void WriteTrajectoryCsv(const std::string& path, const GaitTrajectory& gait) {
  common::WriteFileAtomically(path, FormatTrajectoryCsv(gait));
}

GaitTrajectory ReadTrajectoryCsv(const std::string& path) {
  std::ifstream in = common::OpenInputFileOrRuntimeError(path, "trajectory");
  return ParseTrajectoryCsv(in, path);
}

GaitTrajectory ParseTrajectoryCsv(std::istream& in, const std::string& path) {
  auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error("trajectory " + path + ":" + std::to_string(line) +
                             ": " + what);
  };
  std::string text;
  int line = 1;
  if (!std::getline(in, text) || text != kMagic)
    fail(line, "not a tac2motion gait trajectory (bad first line)");
  std::map<std::string, std::string> meta;
  ++line;
  if (!std::getline(in, text) || text.rfind("# ", 0) != 0)
    fail(line, "missing metadata line");
  std::istringstream fields(text.substr(2));
  for (std::string kv; fields >> kv;) {
    const auto eq = kv.find('=');
    if (eq != std::string::npos) meta[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const char* key :
       {"lid_shape", "lid_radius", "period", "rotation", "knots"})
    if (!meta.count(key)) fail(line, std::string("metadata lacks ") + key);
  GaitTrajectory g;
  try {
    g.lid_shape = meta["lid_shape"];
    g.lid_radius = std::stod(meta["lid_radius"]);
    g.params.period = std::stod(meta["period"]);
    g.rotation = std::stod(meta["rotation"]);
    g.params.knots = std::stoi(meta["knots"]);
    if (meta.count("squeeze")) g.params.squeeze = std::stod(meta["squeeze"]);
    if (meta.count("gait")) g.gait.name = meta["gait"];
  } catch (const std::exception&) {
    fail(line, "malformed metadata value");
  }
  if (!(g.params.period > 0) || g.params.knots < 2)
    fail(line, "period must be > 0 and knots >= 2");
  ++line;
  // The column names must be the ones written (a renamed joint column would
  // silently move a joint's targets to another joint).
  {
    std::string expected = FormatTrajectoryCsv(GaitTrajectory{});
    for (int skip = 0; skip < 2; ++skip)
      expected = expected.substr(expected.find('\n') + 1);
    expected = expected.substr(0, expected.find('\n'));
    if (!std::getline(in, text) || text != expected)
      fail(line, "unexpected column names (expected '" +
                     expected.substr(0, 60) + "...')");
  }
  const int columns = kFixedColumns + sim::kNumHandJoints;
  double previous_time = -1;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty()) continue;
    std::vector<double> values;
    std::istringstream row(text);
    for (std::string cell; std::getline(row, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || !std::isfinite(v))
        fail(line, "bad number '" + cell + "'");
      values.push_back(v);
    }
    if (static_cast<int>(values.size()) != columns)
      fail(line, "expected " + std::to_string(columns) + " columns, got " +
                     std::to_string(values.size()));
    if (!(values[1] >= 0) || values[1] <= previous_time ||
        values[1] > g.params.period + 1e-9)
      fail(line, "knot time " + std::to_string(values[1]) +
                     " must increase within [0, period]");
    previous_time = values[1];
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      const auto& spec = sim::kHandJoints[j];
      const double q = values[kFixedColumns + j];
      if (q < spec.lower - 0.05 || q > spec.upper + 0.05)
        fail(line, std::string(spec.name) + " = " + std::to_string(q) +
                       " rad is outside its range [" +
                       std::to_string(spec.lower) + ", " +
                       std::to_string(spec.upper) + "]");
    }
    // Found by tests/fuzz: a huge phase overflowed the int conversion.
    if (values[2] < 0 || values[2] > 1000 || values[2] != std::floor(values[2]))
      fail(line, "phase " + std::to_string(values[2]) +
                     " is not a phase index in [0, 1000]");
    g.schedule.phase.push_back(static_cast<int>(values[2]));
    g.lid_angle.push_back(values[3]);
    FingerSet contact{};
    for (int f = 0; f < sim::kNumFingers; ++f) contact[f] = values[4 + f] != 0;
    g.schedule.contact.push_back(contact);
    sim::JointValues q;
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      q[j] = values[kFixedColumns + j];
    g.q.push_back(q);
  }
  if (g.knots() != g.params.knots)
    fail(line, "metadata says " + std::to_string(g.params.knots) +
                   " knots, file has " + std::to_string(g.knots()));
  g.schedule.knots = g.knots();
  g.gait = ScheduleFromKnots(g.gait.name, g.schedule);
  return g;
}

}  // namespace t2m::optimization

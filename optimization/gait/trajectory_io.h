// A gait trajectory as CSV (one row per knot: time, phase, lid angle,
// contact flags, the 22 joint positions by their real names) with the
// cycle's metadata in '#' header lines, so pandas and the deploy node read
// the same file. Written atomically.
#ifndef T2M_OPTIMIZATION_GAIT_TRAJECTORY_IO_H_
#define T2M_OPTIMIZATION_GAIT_TRAJECTORY_IO_H_

#include <istream>
#include <string>

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"

namespace t2m::optimization {

std::string FormatTrajectoryCsv(const GaitTrajectory& gait);
void WriteTrajectoryCsv(const std::string& path, const GaitTrajectory& gait);
// Throws std::runtime_error with the file and line on anything malformed.
GaitTrajectory ReadTrajectoryCsv(const std::string& path);
// The same from a stream; `name` stands for the file in messages.
GaitTrajectory ParseTrajectoryCsv(std::istream& in, const std::string& name);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_TRAJECTORY_IO_H_

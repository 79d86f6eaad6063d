// RAII ownership of MuJoCo's C handles and the process-wide error handlers.
#ifndef T2M_SIM_SCENE_MUJOCO_HANDLES_H_
#define T2M_SIM_SCENE_MUJOCO_HANDLES_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace t2m::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Routes mju_error/mju_warning through spdlog. MuJoCo's default error handler
// waits for Enter and exits; ours logs the message at critical level and
// aborts loudly (MuJoCo state is undefined after mju_error, and a C++
// exception must not unwind through MuJoCo's C frames). Idempotent.
void InstallMujocoHandlers();

// Number of MuJoCo warnings reported through the handler since start-up.
long MujocoWarningCount();

// Compiles MJCF held in memory (through MuJoCo's virtual file system, so no
// temporary file is written). Throws std::runtime_error with MuJoCo's message
// on a compile error, and also when the compiler reports a warning.
ModelPtr LoadModelFromXml(const std::string& xml);

// Loads an MJCF file from disk; throws with the file name on failure.
ModelPtr LoadModelFromFile(const std::string& path);

DataPtr MakeData(const mjModel* model);
// A deep copy (mj_copyModel); throws if MuJoCo cannot allocate it.
ModelPtr CopyModel(const mjModel* model);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_MUJOCO_HANDLES_H_

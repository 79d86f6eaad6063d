#include "sim/scene/mujoco_handles.h"

#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "common/input_file.h"

namespace t2m::sim {
namespace {

std::atomic<long> warning_count{0};

void OnMujocoError(const char* msg) {
  spdlog::critical("MuJoCo error: {} (unrecoverable, aborting)", msg);
  spdlog::default_logger()->flush();
  std::abort();
}

void OnMujocoWarning(const char* msg) {
  warning_count.fetch_add(1, std::memory_order_relaxed);
  spdlog::warn("MuJoCo warning: {}", msg);
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnMujocoError;
    mju_user_warning = OnMujocoWarning;
  });
}

long MujocoWarningCount() { return warning_count.load(); }

ModelPtr LoadModelFromXml(const std::string& xml) {
  InstallMujocoHandlers();
  // mjVFS is ~2 MB of fixed arrays: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "tac2motion_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot allocate the scene file");
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());

  char error[1024] = "";
  mjModel* model = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model)
    throw std::runtime_error(std::string("MJCF compile error: ") + error);
  ModelPtr owned(model);
  if (error[0] != '\0')
    throw std::runtime_error(std::string("MJCF compile warning: ") + error);
  return owned;
}

ModelPtr LoadModelFromFile(const std::string& path) {
  common::RequireRegularFile(path, "MJCF");
  InstallMujocoHandlers();
  char error[1024] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!model)
    throw std::runtime_error("cannot load MJCF '" + path + "': " + error);
  return ModelPtr(model);
}

DataPtr MakeData(const mjModel* model) {
  mjData* data = mj_makeData(model);
  if (!data) throw std::runtime_error("mj_makeData failed (out of memory?)");
  return DataPtr(data);
}

ModelPtr CopyModel(const mjModel* model) {
  mjModel* copy = mj_copyModel(nullptr, model);
  if (!copy) throw std::runtime_error("mj_copyModel failed (out of memory?)");
  return ModelPtr(copy);
}

}  // namespace t2m::sim

// Offscreen rendering of a scene with MuJoCo's renderer on a headless EGL
// context (Mesa's surfaceless platform: no display, no GPU needed). RAII
// over the EGL display/context and MuJoCo's visual scene and GL context.
#ifndef T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_
#define T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_

#include <mujoco/mujoco.h>

#include <vector>

namespace t2m::sim {

struct RenderParams {
  int width = 640, height = 480;  // pixels (at most MuJoCo's offscreen buffer)
  double distance = 0.35;         // m, camera to the lid
  double azimuth = 150, elevation = -35;  // degrees
  double lookat_z = 0.16;                 // m, the lid's height
};

class OffscreenRenderer {
 public:
  // Throws std::runtime_error if no EGL/OpenGL context can be made.
  OffscreenRenderer(const mjModel* model, const RenderParams& params = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` and returns the frame as RGB rows, top row first.
  const std::vector<unsigned char>& Render(const mjData* data);
  int width() const { return params_.width; }
  int height() const { return params_.height; }

 private:
  const mjModel* model_;
  RenderParams params_;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext gl_;
  std::vector<unsigned char> flipped_, frame_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_

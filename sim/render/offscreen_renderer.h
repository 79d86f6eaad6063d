// Offscreen rendering of a scene with MuJoCo's renderer on a headless EGL
// context (Mesa's surfaceless platform: no display, no GPU needed). RAII
// over the EGL display/context and MuJoCo's visual scene and GL context.
#ifndef T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_
#define T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace t2m::sim {

struct RenderParams {
  int width = 640, height = 480;  // pixels (at most MuJoCo's offscreen buffer)
  double distance = 0.35;         // m, camera to the lid
  double azimuth = 150, elevation = -35;  // degrees
  double lookat_z = 0.16;                 // m, the lid's height
  bool floor = true;   // a grey floor at z = 0 (drawn only, no physics)
  bool lights = true;  // a key light with shadows and a fill light
  bool taxels = true;  // the taxel sites (group 4), coloured by contact
};

// What a frame shows beyond the physics state.
struct FrameOverlay {
  // Contact degree cd in [0, 1] per taxel site: site_ids[i] gets heat[i],
  // from blue (no contact) to red (cd = 1).
  std::vector<int> site_ids;
  std::vector<double> heat;
  // MuJoCo's text overlay in the top-left corner: one line per entry of
  // both, labels left and values right ("lid rotation", "1.23 rad").
  std::string labels, values;
};

class OffscreenRenderer {
 public:
  // Throws std::runtime_error if no EGL/OpenGL context can be made.
  OffscreenRenderer(const mjModel* model, const RenderParams& params = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` and returns the frame as RGB rows, top row first.
  const std::vector<unsigned char>& Render(const mjData* data,
                                           const FrameOverlay& overlay = {});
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
  std::vector<float> heat_;  // per site, < 0: no overlay colour

  void AddFloorAndLights();
  void ColourTaxels(const FrameOverlay& overlay);
};

}  // namespace t2m::sim

#endif  // T2M_SIM_RENDER_OFFSCREEN_RENDERER_H_

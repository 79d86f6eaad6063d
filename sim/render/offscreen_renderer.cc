#include "sim/render/offscreen_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace t2m::sim {
namespace {

std::string EglError(const char* what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%x", eglGetError());
  return std::string("offscreen rendering: ") + what + " (EGL error " + code +
         "; needs Mesa's EGL: libegl-mesa0, libgl1-mesa-dri)";
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model,
                                     const RenderParams& params)
    : model_(model), params_(params) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                 EGL_DEFAULT_DISPLAY, nullptr)
                                   : EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
    throw std::runtime_error(EglError("no surfaceless EGL display"));
  display_ = display;
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display, attributes, &config, 1, &count) || count < 1 ||
      !eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    throw std::runtime_error(EglError("no OpenGL-capable EGL config"));
  }
  EGLContext context =
      eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglTerminate(display);
    throw std::runtime_error(EglError("cannot make an OpenGL context current"));
  }
  context_ = context;
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  option_.sitegroup[4] = params.taxels ? 1 : 0;  // the taxels
  mjr_defaultContext(&gl_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &gl_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  params_.width = std::min(params_.width, gl_.offWidth);
  params_.height = std::min(params_.height, gl_.offHeight);
  camera_.lookat[2] = params_.lookat_z;
  camera_.distance = params_.distance;
  camera_.azimuth = params_.azimuth;
  camera_.elevation = params_.elevation;
  flipped_.resize(3 * params_.width * params_.height);
  frame_.resize(flipped_.size());
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&gl_);
  mjv_freeScene(&scene_);
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

void OffscreenRenderer::AddFloorAndLights() {
  if (params_.floor && scene_.ngeom < scene_.maxgeom) {
    const mjtNum size[3] = {0.6, 0.6, 0.05}, pos[3] = {0, 0, 0};
    const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const float rgba[4] = {0.42f, 0.44f, 0.47f, 1};
    mjvGeom* floor = scene_.geoms + scene_.ngeom++;
    mjv_initGeom(floor, mjGEOM_PLANE, size, pos, mat, rgba);
    floor->category = mjCAT_DECOR;
  }
  if (!params_.lights) return;
  // A key light above and in front of the hand (casting shadows on the
  // floor) and a weaker fill from the other side.
  const float key[3] = {0.35f, -0.45f, 0.9f}, fill[3] = {-0.5f, 0.4f, 0.5f};
  const float* positions[2] = {key, fill};
  const float strength[2] = {0.7f, 0.3f};
  for (int i = 0; i < 2 && scene_.nlight < mjMAXLIGHT; ++i) {
    mjvLight& light = scene_.lights[scene_.nlight++];
    light = mjvLight{};
    const float* p = positions[i];
    const float norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int j = 0; j < 3; ++j) {
      light.pos[j] = p[j];
      light.dir[j] = -p[j] / norm;
      light.diffuse[j] = strength[i];
      light.specular[j] = 0.3f * strength[i];
      light.ambient[j] = 0.1f * strength[i];
    }
    light.attenuation[0] = 1;
    light.cutoff = 60;
    light.exponent = 2;
    light.directional = 1;
    light.castshadow = i == 0;
  }
}

void OffscreenRenderer::ColourTaxels(const FrameOverlay& overlay) {
  if (overlay.site_ids.empty()) return;
  heat_.assign(model_->nsite, -1.0f);
  for (size_t i = 0; i < overlay.site_ids.size() && i < overlay.heat.size();
       ++i)
    if (overlay.site_ids[i] >= 0 && overlay.site_ids[i] < model_->nsite)
      heat_[overlay.site_ids[i]] =
          static_cast<float>(std::clamp(overlay.heat[i], 0.0, 1.0));
  for (int g = 0; g < scene_.ngeom; ++g) {
    mjvGeom& geom = scene_.geoms[g];
    if (geom.objtype != mjOBJ_SITE || heat_[geom.objid] < 0) continue;
    const float h = heat_[geom.objid];
    geom.rgba[0] = 0.15f + 0.85f * h;  // blue → red with contact
    geom.rgba[1] = 0.35f * (1 - h);
    geom.rgba[2] = 0.9f * (1 - h);
    geom.rgba[3] = 1;
    for (float& size : geom.size) size *= 1.8f;  // 1.2 mm dots: hard to see
  }
}

const std::vector<unsigned char>& OffscreenRenderer::Render(
    const mjData* data, const FrameOverlay& overlay) {
  // Several renderers may share a thread (render --compare).
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE,
                 EGL_NO_SURFACE, static_cast<EGLContext>(context_));
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr,
                  &camera_, mjCAT_ALL, &scene_);
  AddFloorAndLights();
  ColourTaxels(overlay);
  const mjrRect viewport = {0, 0, params_.width, params_.height};
  mjr_render(viewport, &scene_, &gl_);
  if (!overlay.labels.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.labels.c_str(),
                overlay.values.c_str(), &gl_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &gl_);
  const size_t row = 3 * params_.width;  // OpenGL's rows run bottom-up
  for (int y = 0; y < params_.height; ++y)
    std::memcpy(&frame_[y * row], &flipped_[(params_.height - 1 - y) * row],
                row);
  return frame_;
}

}  // namespace t2m::sim

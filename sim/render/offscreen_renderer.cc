#include "sim/render/offscreen_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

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

const std::vector<unsigned char>& OffscreenRenderer::Render(
    const mjData* data) {
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr,
                  &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport = {0, 0, params_.width, params_.height};
  mjr_render(viewport, &scene_, &gl_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &gl_);
  const size_t row = 3 * params_.width;  // OpenGL's rows run bottom-up
  for (int y = 0; y < params_.height; ++y)
    std::memcpy(&frame_[y * row], &flipped_[(params_.height - 1 - y) * row],
                row);
  return frame_;
}

}  // namespace t2m::sim

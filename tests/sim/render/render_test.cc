#include "sim/render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include "sim/scene/scene.h"

namespace t2m::sim {
namespace {

// The default scene after Scene::Reset, to render.
struct SceneAtRest {
  SceneAtRest() : scene(SceneParams{}), data(MakeData(scene.model())) {
    scene.Reset(scene.model(), data.get());
  }
  Scene scene;
  DataPtr data;
};

TEST(OffscreenRenderer, DrawsTheSceneHeadless) {
  const SceneAtRest rest;
  const Scene& scene = rest.scene;
  const mjData* const raw = rest.data.get();
  RenderParams params;
  params.width = 160;
  params.height = 120;
  params.floor = false;  // the floor has its own test below
  OffscreenRenderer renderer(scene.model(), params);
  const std::vector<unsigned char>& frame = renderer.Render(raw);
  ASSERT_EQ(frame.size(), 160u * 120u * 3u);
  // The hand and bottle are lit geometry on a black background: some pixels
  // bright, most dark, and the image is not uniform.
  int bright = 0, dark = 0;
  for (size_t i = 0; i < frame.size(); i += 3) {
    const int luma = frame[i] + frame[i + 1] + frame[i + 2];
    bright += luma > 120;
    dark += luma < 30;
  }
  EXPECT_GT(bright, 500);
  EXPECT_GT(dark, 5000);
  // Moving the camera changes the picture.
  const std::vector<unsigned char> first = frame;
  params.azimuth += 90;
  OffscreenRenderer turned(scene.model(), params);
  EXPECT_NE(turned.Render(raw), first);
}

// Mean luma of the rows [y0, y1) and columns [x0, x1) of an RGB frame.
double MeanLuma(const std::vector<unsigned char>& f, int width, int x0, int x1,
                int y0, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * width + x);
      sum += (f[i] + f[i + 1] + f[i + 2]) / 3.0;
    }
  return sum / ((x1 - x0) * (y1 - y0));
}

TEST(OffscreenRenderer, TheFloorLightsTheLowerPicture) {
  const SceneAtRest rest;
  const Scene& scene = rest.scene;
  const mjData* const raw = rest.data.get();
  RenderParams params;
  params.width = 160;
  params.height = 120;
  params.floor = params.lights = false;
  OffscreenRenderer dark(scene.model(), params);
  const double without = MeanLuma(dark.Render(raw), 160, 0, 40, 90, 120);
  params.floor = params.lights = true;
  OffscreenRenderer lit(scene.model(), params);
  const double with = MeanLuma(lit.Render(raw), 160, 0, 40, 90, 120);
  // The bottom-left corner is background without the floor, floor with it.
  EXPECT_LT(without, 10);
  EXPECT_GT(with, 60);
}

TEST(OffscreenRenderer, DrawsTheOverlayText) {
  const SceneAtRest rest;
  const Scene& scene = rest.scene;
  const mjData* const raw = rest.data.get();
  RenderParams params;
  params.width = 320;
  params.height = 240;
  OffscreenRenderer renderer(scene.model(), params);
  const std::vector<unsigned char> plain = renderer.Render(raw);
  FrameOverlay overlay;
  overlay.labels = "lid rotation\nstep";
  overlay.values = "1.23 rad\n10 / 300";
  const std::vector<unsigned char> text = renderer.Render(raw, overlay);
  // The text is light on the dark sky in the top-left corner, and only there.
  EXPECT_GT(MeanLuma(text, 320, 0, 160, 0, 40),
            MeanLuma(plain, 320, 0, 160, 0, 40) + 5);
  EXPECT_NEAR(MeanLuma(text, 320, 0, 320, 120, 240),
              MeanLuma(plain, 320, 0, 320, 120, 240), 0.5);
  // Taxels coloured by contact change the picture where they are drawn.
  FrameOverlay hot;
  hot.site_ids = scene.index().taxel_site;
  hot.heat.assign(hot.site_ids.size(), 1.0);
  FrameOverlay cold = hot;
  cold.heat.assign(cold.site_ids.size(), 0.0);
  const std::vector<unsigned char> hot_frame = renderer.Render(raw, hot);
  EXPECT_NE(hot_frame, renderer.Render(raw, cold));
}

}  // namespace
}  // namespace t2m::sim

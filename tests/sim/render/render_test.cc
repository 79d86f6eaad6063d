#include "sim/render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include "sim/scene/scene.h"

namespace t2m::sim {
namespace {

TEST(OffscreenRenderer, DrawsTheSceneHeadless) {
  const Scene scene(SceneParams{});
  DataPtr data = MakeData(scene.model());
  scene.Reset(scene.model(), data.get());
  RenderParams params;
  params.width = 160;
  params.height = 120;
  OffscreenRenderer renderer(scene.model(), params);
  const std::vector<unsigned char>& frame = renderer.Render(data.get());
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
  EXPECT_NE(turned.Render(data.get()), first);
}

}  // namespace
}  // namespace t2m::sim

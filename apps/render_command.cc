// `tac2motion render`: a rollout of any controller, rendered offscreen
// (MuJoCo on headless EGL) and encoded with ffmpeg, so that a user can watch
// what a controller does. ffmpeg runs without a shell (video_encoder.h).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/output_paths.h"
#include "apps/video_encoder.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::apps {
namespace {

struct RenderOptions {
  ControllerChoice choice;
  std::string config, lid = "cylinder", out = "rollout.mp4";
  std::vector<std::string> overrides;
  int steps = 300;  // policy steps (5 s at 60 Hz)
  uint64_t seed = 1;
  sim::RenderParams render;
};

void RunRender(const RenderOptions& o) {
  CheckWritableFile(o.out);  // before the scene and the controller load
  const sim::EnvParams env =
      EnvParamsFor(o.choice, o.config, o.overrides, o.lid);
  const double rate = 1.0 / env.PolicyDt();
  auto controller = MakeControllerFactory(o.choice, env, rate)();
  const sim::Scene scene(env.scene);
  sim::LidEnv lid_env(
      scene, env,
      rl::MakeTactileEncoder(env.tactile.encoder, env.scene.taxels_per_finger));
  sim::OffscreenRenderer renderer(lid_env.model(), o.render);
  const int every = std::max(1, static_cast<int>(std::lround(rate / 30)));
  VideoEncoder video(o.out, renderer.width(), renderer.height(), rate / every);
  lid_env.Reset(o.seed);
  controller->Reset(sim::ControlContextFor(env));
  std::vector<double> obs(lid_env.layout().obs_dim);
  sim::JointValues action{};
  int frames = 0;
  double rotation = 0;
  for (int t = 0; t < o.steps; ++t) {
    if (t % every == 0) {
      video.Write(renderer.Render(lid_env.data()));
      ++frames;
    }
    lid_env.ObservationDouble(obs.data());
    controller->Act(lid_env.layout(), obs.data(), action.data());
    const sim::StepResult r = lid_env.Step(action.data());
    rotation += r.lid_delta;
    if (r.terminated || r.truncated) break;
  }
  video.Finish();
  std::printf(
      "rendered %d frames (%dx%d, %.0f fps), lid rotation %.2f rad; wrote %s\n",
      frames, renderer.width(), renderer.height(), rate / every, rotation,
      o.out.c_str());
}

}  // namespace

void RegisterRenderCommands(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "video of a rollout (offscreen MuJoCo + ffmpeg)");
  AddControllerOptions(*cmd, o->choice);
  cmd->add_option("--config", o->config, "env config");
  cmd->add_option("--set", o->overrides, "env override key=value");
  cmd->add_option("--lid", o->lid, "cylinder | square | hexagon")
      ->check(CLI::IsMember({"cylinder", "square", "hexagon"}));
  cmd->add_option("--out", o->out, "video file (.mp4)");
  cmd->add_option("--steps", o->steps, "policy steps")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "episode seed")->check(Seed());
  cmd->add_option("--width", o->render.width, "pixels")
      ->check(CLI::Range(16, 1280));
  cmd->add_option("--height", o->render.height, "pixels")
      ->check(CLI::Range(16, 720));
  cmd->add_option("--azimuth", o->render.azimuth, "camera azimuth (deg)");
  cmd->add_option("--elevation", o->render.elevation, "camera elevation (deg)");
  cmd->add_option("--distance", o->render.distance, "camera distance (m)");
  cmd->callback([o] { RunRender(*o); });
}

}  // namespace t2m::apps

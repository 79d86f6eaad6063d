// `tac2motion render`: a rollout of any controller, rendered offscreen
// (MuJoCo on headless EGL) and encoded with ffmpeg, so that a user can watch
// what a controller does. ffmpeg runs without a shell (video_encoder.h).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/output_paths.h"
#include "apps/video_encoder.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::apps {
namespace {

struct RenderOptions {
  ControllerChoice choice;
  std::vector<std::string> compare;  // two controller specs side by side
  std::string config, lid = sim::LidShapeRegistry().front().name,
                      out = "rollout.mp4";
  std::vector<std::string> overrides;
  int steps = 300;  // policy steps (5 s at 60 Hz)
  uint64_t seed = 1;
  sim::RenderParams render;
};

// A registered controller's name or a policy file; --trajectory goes to the
// controllers that take one, --planner-set to the sampling MPC.
ControllerChoice ChoiceFromSpec(const std::string& spec,
                                const ControllerChoice& given) {
  const std::string& trajectory = given.trajectory;
  ControllerChoice c;
  if (spec == "sampling") c.planner_settings = given.planner_settings;
  const bool policy =
      spec.size() > 3 && spec.compare(spec.size() - 3, 3, ".pt") == 0;
  (policy ? c.policy : c.controller) = spec;
  if (!policy && FindController(spec, kUseRender).takes_trajectory)
    c.trajectory = trajectory;
  return c;
}

// One rollout being rendered: its env, controller and camera.
class RenderedRollout {
 public:
  RenderedRollout(const ControllerChoice& choice, const RenderOptions& o)
      : label_(ControllerLabel(choice)),
        assembly_(EnvParamsFor(choice, o.config, o.overrides, o.lid)),
        owned_env_(assembly_.MakeEnv()),
        env_(*owned_env_),
        controller_(
            MakeControllerFactory(choice, assembly_, rate(), kUseRender)()),
        renderer_(env_.model(), o.render),
        obs_(env_.layout().obs_dim) {
    env_.Reset(o.seed);  // the same episode for every rollout
    controller_->Reset(sim::ControlContextFor(assembly_.params()));
  }

  double rate() const { return assembly_.params().PolicyRate(); }
  double rotation() const { return rotation_; }
  bool ended() const { return ended_; }
  const std::string& label() const { return label_; }
  int width() const { return renderer_.width(); }
  int height() const { return renderer_.height(); }

  // One policy step; an ended episode holds its last state.
  void Step() {
    if (ended_) return;
    env_.ObservationDouble(obs_.data());
    controller_->Observe(sim::SimulatedFeedback(env_.scene(), env_.data()));
    controller_->Act(env_.layout(), obs_.data(), action_.data());
    const sim::StepResult r = env_.Step(action_.data());
    rotation_ += r.lid_delta;
    ++steps_;
    ended_ = r.terminated || r.truncated;
  }

  const std::vector<unsigned char>& Frame(int total_steps) {
    sim::FrameOverlay overlay;
    overlay.site_ids = assembly_.scene().index().taxel_site;
    overlay.heat = env_.tactile().penetration;
    char values[160];
    std::snprintf(values, sizeof(values), "%s\n%.2f rad (%.2f rev)\n%d / %d%s",
                  label_.c_str(), rotation_, rotation_ / (2 * M_PI), steps_,
                  total_steps, ended_ ? " (ended)" : "");
    overlay.labels = "controller\nlid rotation\nstep";
    overlay.values = values;
    return renderer_.Render(env_.data(), overlay);
  }

 private:
  std::string label_;
  sim::EnvAssembly assembly_;
  std::unique_ptr<sim::LidEnv> owned_env_;
  sim::LidEnv& env_;
  std::unique_ptr<sim::Controller> controller_;
  sim::OffscreenRenderer renderer_;
  std::vector<double> obs_;
  sim::JointValues action_{};
  double rotation_ = 0;
  int steps_ = 0;
  bool ended_ = false;
};

void RunRender(const RenderOptions& o) {
  // Before the scene and the controller load.
  std::vector<NamedPath> inputs = {{"--policy", o.choice.policy},
                                   {"--config", o.config},
                                   {"--trajectory", o.choice.trajectory}};
  for (const std::string& spec : o.compare)
    inputs.push_back({"--compare", spec});
  CheckOutputs({{"--out", o.out}}, inputs);
  std::vector<std::unique_ptr<RenderedRollout>> rollouts;
  if (!o.compare.empty()) {
    if (!o.choice.policy.empty() || !o.choice.controller.empty())
      throw std::invalid_argument(
          "--compare names both controllers: drop --policy/--controller");
    for (const std::string& spec : o.compare)
      rollouts.push_back(
          std::make_unique<RenderedRollout>(ChoiceFromSpec(spec, o.choice), o));
  } else {
    rollouts.push_back(std::make_unique<RenderedRollout>(o.choice, o));
  }
  const double rate = rollouts[0]->rate();
  for (const auto& r : rollouts)
    if (std::abs(r->rate() - rate) > 1e-9)
      throw std::invalid_argument(
          "--compare: the two controllers run at different control rates");
  const int every = std::max(1, static_cast<int>(std::lround(rate / 30)));
  const int w = rollouts[0]->width(), h = rollouts[0]->height();
  const int n = static_cast<int>(rollouts.size());
  VideoEncoder video(o.out, w * n, h, rate / every);
  std::vector<unsigned char> frame(3 * static_cast<size_t>(w) * n * h);
  int frames = 0;
  for (int t = 0; t <= o.steps; ++t) {
    if (t % every == 0 || t == o.steps) {
      // Side by side: row y of rollout i at columns [i·w, (i+1)·w).
      for (int i = 0; i < n; ++i) {
        const std::vector<unsigned char>& part = rollouts[i]->Frame(o.steps);
        for (int y = 0; y < h; ++y)
          std::memcpy(&frame[3 * (static_cast<size_t>(y) * w * n + i * w)],
                      &part[3 * static_cast<size_t>(y) * w], 3 * w);
      }
      video.Write(frame);
      ++frames;
    }
    if (n == 1 && rollouts[0]->ended()) break;  // nothing more to show
    if (t < o.steps)
      for (auto& r : rollouts) r->Step();
  }
  video.Finish();
  std::printf("rendered %d frames (%dx%d, %.0f fps, seed %llu)", frames, w * n,
              h, rate / every, static_cast<unsigned long long>(o.seed));
  for (const auto& r : rollouts)
    std::printf("; %s: lid rotation %.2f rad", r->label().c_str(),
                r->rotation());
  std::printf("; wrote %s\n", o.out.c_str());
}

}  // namespace

void RegisterRenderCommands(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "video of a rollout (offscreen MuJoCo + ffmpeg)");
  AddControllerOptions(*cmd, o->choice, kUseRender);
  cmd->add_option("--compare", o->compare,
                  "two controllers side by side on the same seed: " +
                      ControllerChoices(kUseRender) + " or a policy .pt")
      ->expected(2);
  cmd->add_option("--config", o->config,
                  "env config (default: a policy's own training config)");
  cmd->add_option("--set", o->overrides, "env override key=value");
  cmd->add_option("--lid", o->lid, sim::LidShapeChoices())
      ->check(CLI::IsMember(sim::LidShapeNames()));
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

// `tac2motion scene export|check`: write the generated MJCF, or load it,
// settle it and report its size, contacts and step time.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/atomic_file.h"
#include "sim/scene/scene.h"

namespace t2m::apps {
namespace {

struct SceneOptions {
  std::string lid = sim::LidShapeRegistry().front().name;
  double radius = 0.040;
  int taxels = 8;
  double seconds = 10.0;
  std::string out = "scene.xml";
};

sim::SceneParams ToParams(const SceneOptions& o) {
  sim::SceneParams p;
  p.lid.shape = sim::ParseLidShape(o.lid);
  p.lid.radius = o.radius;
  p.taxels_per_finger = o.taxels;
  p.Validate();
  return p;
}

void AddSceneOptions(CLI::App* cmd, SceneOptions& o) {
  cmd->add_option("--lid", o.lid, sim::LidShapeChoices())
      ->check(CLI::IsMember(sim::LidShapeNames()));
  cmd->add_option("--radius", o.radius,
                  "lid radius or half-width [m], 0.030-0.045");
  cmd->add_option("--taxels", o.taxels, "taxels per fingertip (>= 1)");
}

void RunCheck(const SceneOptions& o) {
  const sim::Scene scene(ToParams(o));
  const mjModel* m = scene.model();
  sim::DataPtr data = sim::MakeData(m);
  scene.Reset(m, data.get());
  const double lid0 = scene.LidAngle(data.get());
  const int steps = static_cast<int>(o.seconds / m->opt.timestep);
  int max_contacts = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    mj_step(m, data.get());
    max_contacts = std::max(max_contacts, data->ncon);
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  std::printf("scene %s radius %.3f m: nq %d nv %d nu %d ngeom %d nsite %d\n",
              o.lid.c_str(), o.radius, m->nq, m->nv, m->nu, m->ngeom, m->nsite);
  std::printf(
      "settled %.1f s (%d steps): contacts now %d (max %d), "
      "lid drift %.2e rad, %.1f us/step\n",
      o.seconds, steps, data->ncon, max_contacts,
      scene.LidAngle(data.get()) - lid0, 1e6 * elapsed / steps);
}

}  // namespace

void RegisterSceneCommands(CLI::App& app) {
  CLI::App* scene =
      app.add_subcommand("scene", "generate and inspect the MJCF scene");
  scene->require_subcommand(1);
  auto options = std::make_shared<SceneOptions>();

  CLI::App* exp = scene->add_subcommand("export", "write the generated MJCF");
  AddSceneOptions(exp, *options);
  exp->add_option("--out", options->out, "output MJCF path");
  exp->callback([options] {
    CheckOutputs({{"--out", options->out}});
    const sim::Scene scene(ToParams(*options));  // compiles: proves it loads
    common::WriteFileAtomically(options->out, scene.xml());
    std::printf("wrote %s (%zu bytes)\n", options->out.c_str(),
                scene.xml().size());
  });

  CLI::App* check =
      scene->add_subcommand("check", "load, settle, report size and step time");
  AddSceneOptions(check, *options);
  check
      ->add_option("--seconds", options->seconds, "simulated settling time [s]")
      ->check(FiniteIn(0.01, 3600));
  check->callback([options] { RunCheck(*options); });
}

}  // namespace t2m::apps

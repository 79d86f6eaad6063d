#include "sim/task/env_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"

namespace t2m::sim {
namespace {

using Bindings = common::ConfigBindings<EnvParams>;

Bindings MakeBindings() {
  Bindings b;
  auto num = [&b](const std::string& key, double& (*ref)(EnvParams&)) {
    b.Field(key, ref);
  };
  auto integer = [&b](const std::string& key, int& (*ref)(EnvParams&)) {
    b.Field(key, ref);
  };
  auto flag = [&b](const std::string& key, bool& (*ref)(EnvParams&)) {
    b.Field(key, ref);
  };
  b.Bind("lid.shape", [](EnvParams& p, const YAML::Node& n) {
    p.scene.lid.shape = ParseLidShape(n.as<std::string>());
  });
  num("lid.radius", [](EnvParams& p) -> double& { return p.scene.lid.radius; });
  num("lid.height", [](EnvParams& p) -> double& { return p.scene.lid.height; });
  num("lid.mass", [](EnvParams& p) -> double& { return p.scene.lid.mass; });
  num("lid.friction",
      [](EnvParams& p) -> double& { return p.scene.lid.friction; });
  num("lid.stiffness",
      [](EnvParams& p) -> double& { return p.scene.lid.stiffness; });
  num("lid.damping",
      [](EnvParams& p) -> double& { return p.scene.lid.damping; });
  num("lid.friction_loss",
      [](EnvParams& p) -> double& { return p.scene.lid.friction_loss; });
  num("lid.armature",
      [](EnvParams& p) -> double& { return p.scene.lid.armature; });
  integer("lid.num_guides",
          [](EnvParams& p) -> int& { return p.scene.lid.num_guides; });
  integer("scene.taxels_per_finger",
          [](EnvParams& p) -> int& { return p.scene.taxels_per_finger; });
  integer("scene.max_contacts",
          [](EnvParams& p) -> int& { return p.scene.max_contacts; });
  integer("scene.max_constraint_rows",
          [](EnvParams& p) -> int& { return p.scene.max_constraint_rows; });
  num("scene.timestep",
      [](EnvParams& p) -> double& { return p.scene.timestep; });
  num("scene.fingertip_friction",
      [](EnvParams& p) -> double& { return p.scene.fingertip_friction; });
  integer("control.substeps",
          [](EnvParams& p) -> int& { return p.control.substeps; });
  num("control.ema", [](EnvParams& p) -> double& { return p.control.ema; });
  num("control.action_scale",
      [](EnvParams& p) -> double& { return p.control.action_scale; });
  num("control.action_clip",
      [](EnvParams& p) -> double& { return p.control.action_clip; });
  integer("control.max_episode_steps",
          [](EnvParams& p) -> int& { return p.control.max_episode_steps; });
  b.Bind("reward.variant", [](EnvParams& p, const YAML::Node& n) {
    p.reward.variant = ParseRewardVariant(n.as<std::string>());
  });
  num("reward.contact_pressure",
      [](EnvParams& p) -> double& { return p.reward.contact_pressure; });
  num("reward.contact_release",
      [](EnvParams& p) -> double& { return p.reward.contact_release; });
  num("reward.rotation",
      [](EnvParams& p) -> double& { return p.reward.rotation; });
  num("reward.angle", [](EnvParams& p) -> double& { return p.reward.angle; });
  num("reward.action", [](EnvParams& p) -> double& { return p.reward.action; });
  num("reward.work", [](EnvParams& p) -> double& { return p.reward.work; });
  num("reward.gaiting",
      [](EnvParams& p) -> double& { return p.reward.gaiting; });
  num("reward.baseline_twist",
      [](EnvParams& p) -> double& { return p.reward.baseline_twist; });
  num("reward.baseline_distance",
      [](EnvParams& p) -> double& { return p.reward.baseline_distance; });
  num("reward.baseline_pose",
      [](EnvParams& p) -> double& { return p.reward.baseline_pose; });
  num("reward.baseline_action",
      [](EnvParams& p) -> double& { return p.reward.baseline_action; });
  num("reward.baseline_work",
      [](EnvParams& p) -> double& { return p.reward.baseline_work; });
  flag("randomization.action_noise",
       [](EnvParams& p) -> bool& { return p.randomization.action_noise; });
  num("randomization.action_noise_std",
      [](EnvParams& p) -> double& { return p.randomization.action_noise_std; });
  flag("randomization.joint_noise",
       [](EnvParams& p) -> bool& { return p.randomization.joint_noise; });
  num("randomization.joint_noise_std",
      [](EnvParams& p) -> double& { return p.randomization.joint_noise_std; });
  flag("randomization.lid_friction",
       [](EnvParams& p) -> bool& { return p.randomization.lid_friction; });
  num("randomization.lid_friction_min",
      [](EnvParams& p) -> double& { return p.randomization.lid_friction_min; });
  num("randomization.lid_friction_max",
      [](EnvParams& p) -> double& { return p.randomization.lid_friction_max; });
  // A YAML list or a comma-separated string (`--set ...=cylinder,square`).
  b.Bind("randomization.lid_shapes", [](EnvParams& p, const YAML::Node& n) {
    std::vector<std::string> names;
    if (n.IsSequence()) {
      names = n.as<std::vector<std::string>>();
    } else {
      std::stringstream list(n.as<std::string>());
      for (std::string name; std::getline(list, name, ',');)
        if (!name.empty()) names.push_back(name);
    }
    p.randomization.lid_shapes.clear();
    for (const auto& name : names)
      p.randomization.lid_shapes.push_back(ParseLidShape(name));
  });
  flag("randomization.lid_radius",
       [](EnvParams& p) -> bool& { return p.randomization.lid_radius; });
  num("randomization.lid_radius_min",
      [](EnvParams& p) -> double& { return p.randomization.lid_radius_min; });
  num("randomization.lid_radius_max",
      [](EnvParams& p) -> double& { return p.randomization.lid_radius_max; });
  integer("randomization.lid_radius_count", [](EnvParams& p) -> int& {
    return p.randomization.lid_radius_count;
  });
  num("init.pregrasp_standoff",
      [](EnvParams& p) -> double& { return p.init.pregrasp_standoff; });
  num("init.joint_range",
      [](EnvParams& p) -> double& { return p.init.joint_range; });
  num("init.lid_angle_range",
      [](EnvParams& p) -> double& { return p.init.lid_angle_range; });
  num("tactile.epsilon",
      [](EnvParams& p) -> double& { return p.tactile.epsilon; });
  b.Bind("tactile.encoder", [](EnvParams& p, const YAML::Node& n) {
    p.tactile.encoder = n.as<std::string>();
  });
  num("termination_distance",
      [](EnvParams& p) -> double& { return p.termination_distance; });
  // `virtual_torque: auto|on|off`, or a section with `mode` and the details.
  auto mode = [](EnvParams& p, const YAML::Node& n) {
    const std::string v = n.as<std::string>();
    bool flag = false;
    if (v == "auto")
      p.virtual_torque.mode = VirtualTorqueMode::kAuto;
    else if (YAML::convert<bool>::decode(n, flag))
      p.virtual_torque.mode =
          flag ? VirtualTorqueMode::kOn : VirtualTorqueMode::kOff;
    else
      throw std::invalid_argument("virtual_torque '" + v +
                                  "': expected auto, on or off");
  };
  b.Bind("virtual_torque", mode);
  b.Bind("virtual_torque.mode", mode);
  num("virtual_torque.max_torque",
      [](EnvParams& p) -> double& { return p.virtual_torque.max_torque; });
  num("virtual_torque.mu", [](EnvParams& p) -> double& {
    return p.virtual_torque.model.tangential.mu;
  });
  num("virtual_torque.sigma0", [](EnvParams& p) -> double& {
    return p.virtual_torque.model.tangential.sigma0;
  });
  return b;
}

}  // namespace

EnvParams ParseEnvConfig(const std::string& text,
                         const std::vector<std::string>& overrides,
                         const std::string& source) {
  static const Bindings bindings = MakeBindings();
  EnvParams params;
  const YAML::Node root = common::LoadYaml(text, source);
  try {
    if (root.IsMap()) {
      // A train config (or a run's config.yaml) also has a `ppo:` section,
      // which is the trainer's: the env reads everything else.
      YAML::Node env = YAML::Clone(root);
      env.remove("ppo");
      bindings.ApplyMap(params, env, "", source);
    } else if (!root.IsNull()) {
      bindings.ApplyMap(params, root, "", source);  // names the problem
    }
  } catch (const YAML::Exception& e) {  // anything yaml-cpp still refuses
    throw std::invalid_argument(source + ": malformed YAML: " + e.msg);
  }
  for (const std::string& o : overrides) bindings.ApplyOverride(params, o);
  try {
    params.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return params;
}

void RequireConfigFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument("cannot read config '" + path + "': " +
                                (std::filesystem::exists(path)
                                     ? "not a regular file"
                                     : "no such file"));
}

EnvParams LoadEnvConfig(const std::string& path,
                        const std::vector<std::string>& overrides) {
  RequireConfigFile(path);
  YAML::Node probe;
  try {
    probe = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument("cannot read config '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": YAML syntax error: " + e.msg);
  }
  YAML::Emitter out;
  out << probe;
  return ParseEnvConfig(out.c_str(), overrides, path);
}

EnvParams LoadEnvConfigForLid(const std::string& path,
                              std::vector<std::string> overrides,
                              const std::string& lid_shape) {
  overrides.push_back("lid.shape=" + lid_shape);
  return path.empty() ? ParseEnvConfig("", overrides)
                      : LoadEnvConfig(path, overrides);
}

}  // namespace t2m::sim

// Registration of the CLI subcommands; each lives in its own *_command.cc.
#ifndef T2M_APPS_COMMANDS_H_
#define T2M_APPS_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace t2m::apps {

// scene export | check
void RegisterSceneCommands(CLI::App& app);
// env rollout
void RegisterEnvCommands(CLI::App& app);
// train (PPO)
void RegisterTrainCommands(CLI::App& app);
// eval (RS, RT, SR)
void RegisterEvalCommands(CLI::App& app);
// tactile pretrain
void RegisterTactileCommands(CLI::App& app);
// gait (optimize + demos)
void RegisterGaitCommands(CLI::App& app);
// hwsim | deploy | hwping | estop
void RegisterHwCommands(CLI::App& app);
// compare (the paper's table)
void RegisterCompareCommands(CLI::App& app);
// render (video)
void RegisterRenderCommands(CLI::App& app);
// ros-adapter (the real hand's ROS 1 driver behind the DDS bridge)
void RegisterRosCommands(CLI::App& app);
// policy info | convert
void RegisterPolicyCommands(CLI::App& app);
// config docs (the generated key reference)
void RegisterConfigCommands(CLI::App& app);
// report RUN (the run's HTML page)
void RegisterReportCommands(CLI::App& app);

}  // namespace t2m::apps

#endif  // T2M_APPS_COMMANDS_H_

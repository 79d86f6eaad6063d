// Registration of the CLI subcommands; each lives in its own *_command.cc.
#ifndef T2M_APPS_COMMANDS_H_
#define T2M_APPS_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace t2m::apps {

void RegisterSceneCommands(CLI::App& app);    // scene export | check
void RegisterEnvCommands(CLI::App& app);      // env rollout
void RegisterTrainCommands(CLI::App& app);    // train (PPO)
void RegisterEvalCommands(CLI::App& app);     // eval (RS, RT, SR)
void RegisterTactileCommands(CLI::App& app);  // tactile pretrain
void RegisterGaitCommands(CLI::App& app);     // gait (optimize + demos)
void RegisterHwCommands(CLI::App& app);
void RegisterCompareCommands(CLI::App& app);  // compare (paper's table)
void RegisterRenderCommands(
    CLI::App& app);  // render (video)       // hwsim | deploy | hwping | estop

}  // namespace t2m::apps

#endif  // T2M_APPS_COMMANDS_H_

// Every key of an env config, declared once (common/config_fields.h): the
// scene's (sim/scene/scene_fields.h) and the task's (control.*, reward.*,
// randomization.*, init.*, tactile.*, virtual_torque.*). env_config.cc
// parses with these bindings, EnvParams::Validate() checks these ranges,
// and `tac2motion config docs` writes docs/config.md from them.
#ifndef T2M_SIM_TASK_ENV_FIELDS_H_
#define T2M_SIM_TASK_ENV_FIELDS_H_

#include <string>

#include "common/config_fields.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

const common::ConfigFields<EnvParams>& EnvFields();

// docs/config.md's env section: every key with its default and range.
std::string EnvConfigReference();

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ENV_FIELDS_H_

# tac2motion::rl — PPO with libtorch. The only library that includes libtorch.
add_library(t2m_rl
  actor_critic.cc
  blas_library.cc
  checkpoint.cc
  checkpoint_header.cc
  gae.cc
  learned_tactile_encoder.cc
  policy_controller.cc
  policy_file.cc
  torchscript_export.cc
  ppo_loss.cc
  ppo_params.cc
  ppo_trainer.cc
  ppo_update.cc
  ppo_warm_start.cc
  demo_dataset.cc
  distributed/launch_settings.cc
  distributed/process_group.cc
  distributed/rank_merge.cc
  rollout_collector.cc
  running_stats.cc
  tactile_autoencoder.cc
  tactile_dataset.cc
  tactile_pretraining.cc
  tactile_encoder_factory.cc
  train_config.cc
  vector_env.cc
  zip_integrity.cc
)
add_library(tac2motion::rl ALIAS t2m_rl)
target_include_directories(t2m_rl PUBLIC ${PROJECT_SOURCE_DIR})
# zlib: the CRC-32 of the policy files' zip entries (rl/zip_integrity.h).
find_package(ZLIB REQUIRED)
target_link_libraries(t2m_rl PUBLIC tac2motion::sim ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS}
  PRIVATE ZLIB::ZLIB)
# libtorch's headers trip -Wextra (unused parameters); keep our code strict.
target_include_directories(t2m_rl SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})

# The version a policy file records (the commit checked out at configure).
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE T2M_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(T2M_TOOLKIT_VERSION "${PROJECT_VERSION}")
if(T2M_GIT_COMMIT)
  string(APPEND T2M_TOOLKIT_VERSION "+g${T2M_GIT_COMMIT}")
endif()
set_source_files_properties(policy_file.cc PROPERTIES
  COMPILE_DEFINITIONS T2M_TOOLKIT_VERSION="${T2M_TOOLKIT_VERSION}")

# Distributed training uses c10d (TCPStore, ProcessGroupGloo), which Debian's
# libtorch_cpu exports; its Gloo headers come from libgloo-dev and are only
# enabled with USE_C10D_GLOO, which TorchConfig.cmake does not define.
find_path(GLOO_INCLUDE_DIR gloo/algorithm.h)
if(NOT GLOO_INCLUDE_DIR)
  message(FATAL_ERROR "gloo/algorithm.h not found: install libgloo-dev "
                      "(bash scripts/install-deps.sh)")
endif()
set_source_files_properties(distributed/process_group.cc PROPERTIES
  COMPILE_DEFINITIONS USE_C10D_GLOO)
target_include_directories(t2m_rl SYSTEM PRIVATE ${GLOO_INCLUDE_DIR})

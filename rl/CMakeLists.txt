# tac2motion::rl — PPO with libtorch. The only library that includes libtorch.
add_library(t2m_rl
  actor_critic.cc
  blas_library.cc
  checkpoint.cc
  gae.cc
  learned_tactile_encoder.cc
  policy_controller.cc
  ppo_loss.cc
  ppo_trainer.cc
  ppo_update.cc
  ppo_warm_start.cc
  demo_dataset.cc
  rollout_collector.cc
  running_stats.cc
  tactile_autoencoder.cc
  tactile_encoder_factory.cc
  train_config.cc
  vector_env.cc
)
add_library(tac2motion::rl ALIAS t2m_rl)
target_include_directories(t2m_rl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_rl PUBLIC tac2motion::sim ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
# libtorch's headers trip -Wextra (unused parameters); keep our code strict.
target_include_directories(t2m_rl SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})

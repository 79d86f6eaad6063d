# The command line end to end: exit codes and one-line errors of the real
# binary, started as a separate process.
t2m_add_test(apps_cli_test cli_test.cc LIBS tac2motion::sim)
add_dependencies(apps_cli_test tac2motion)
target_compile_definitions(apps_cli_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_cli_test PRIVATE ${PROJECT_SOURCE_DIR})

# Distributed training end to end: ranks as processes on 127.0.0.1.
t2m_add_test(apps_distributed_train_test distributed_train_test.cc
  LIBS tac2motion::rl)
add_dependencies(apps_distributed_train_test tac2motion)
target_compile_definitions(apps_distributed_train_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_distributed_train_test PRIVATE ${PROJECT_SOURCE_DIR})

# Self-describing policy files from the command line.
t2m_add_test(apps_policy_cli_test policy_cli_test.cc LIBS tac2motion::rl)
add_dependencies(apps_policy_cli_test tac2motion)
target_compile_definitions(apps_policy_cli_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_policy_cli_test PRIVATE ${PROJECT_SOURCE_DIR})

# benchmarks/paper_table.sh end to end on a tiny budget: restart, skip, tables.
t2m_add_test(apps_paper_table_script_test paper_table_script_test.cc)
add_dependencies(apps_paper_table_script_test tac2motion)
target_compile_definitions(apps_paper_table_script_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_paper_table_script_test PRIVATE ${PROJECT_SOURCE_DIR})

# benchmarks/sim2sim_table.py: a partial run adds to the record, loses nothing.
t2m_add_test(apps_sim2sim_table_script_test sim2sim_table_script_test.cc)
target_compile_definitions(apps_sim2sim_table_script_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_sim2sim_table_script_test PRIVATE ${PROJECT_SOURCE_DIR})

# Every registered controller builds and runs on every registered lid.
t2m_add_test(apps_controller_registry_test controller_registry_test.cc
  LIBS t2m_apps_controllers)

# The second hostile list (issue 37): each defect as found, now one line.
find_package(ZLIB REQUIRED)
t2m_add_test(apps_hardening_test hardening_test.cc
  LIBS tac2motion::common ZLIB::ZLIB)
add_dependencies(apps_hardening_test tac2motion)
target_compile_definitions(apps_hardening_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_hardening_test PRIVATE ${PROJECT_SOURCE_DIR})

# The output rule (issue 60): every writing command, one line, nothing lost.
t2m_add_test(apps_output_rule_test output_rule_test.cc
  LIBS t2m_apps_files)
add_dependencies(apps_output_rule_test tac2motion)
target_compile_definitions(apps_output_rule_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_output_rule_test PRIVATE ${PROJECT_SOURCE_DIR})

# The run report: its page (GoogleTest) and the page rendered by headless
# Chromium from a real run folder.
t2m_add_test(apps_report_test report_test.cc LIBS t2m_apps_report)
add_test(NAME apps_report_render
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_render_test.sh
          $<TARGET_FILE:tac2motion> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps_report_render PROPERTIES TIMEOUT 300)

# `make demo`'s steps on a tiny budget (scripts/demo.sh with its knobs).
add_test(NAME apps_demo_steps
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(apps_demo_steps PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# The command line end to end: exit codes and one-line errors of the real
# binary, started as a separate process.
t2m_add_test(apps_cli_test cli_test.cc LIBS tac2motion::sim)
add_dependencies(apps_cli_test tac2motion)
target_compile_definitions(apps_cli_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(apps_cli_test PRIVATE ${PROJECT_SOURCE_DIR})

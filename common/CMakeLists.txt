# tac2motion::common — helpers with no MuJoCo in them, used by every layer:
# atomic file writes, parameter checks, config bindings (yaml-cpp), the
# thread pool, XML escaping, fingertip geometry and constants.
add_library(t2m_common
  atomic_file.cc
  csv_table.cc
  input_file.cc
  memory_check.cc
  config_bindings.cc
  config_fields.cc
  thread_pool.cc
  xml_escape.cc
)
add_library(tac2motion::common ALIAS t2m_common)
target_include_directories(t2m_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_common PUBLIC Threads::Threads yaml-cpp)

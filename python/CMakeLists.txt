# `import tac2motion`: the batched env, evaluate() and policies for Python
# (pybind11 over the same libraries the command-line program links). Built
# into build/python/tac2motion/ next to the pure-Python part; use it with
#   PYTHONPATH=build/python /usr/bin/python3
# Debian's interpreter is the one whose packages (numpy, torch) the module
# and its tests use, not whichever python3 comes first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the module")
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "tac2motion Python module: skipped (install python3-dev "
                 "and pybind11-dev: bash scripts/install-deps.sh)")
  return()
endif()

set(T2M_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/tac2motion)
# NO_EXTRAS: no LTO (a minute-long serial link for no measurable gain:
# the time is spent in the libraries, not across the binding calls).
pybind11_add_module(t2m_python_core NO_EXTRAS
  bindings/module.cc
  bindings/array_views.cc
  bindings/vector_env_binding.cc
  bindings/evaluate_binding.cc
  bindings/policy_binding.cc
)
set_target_properties(t2m_python_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${T2M_PYTHON_DIR})
target_include_directories(t2m_python_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_python_core PRIVATE t2m_apps_controllers
  tac2motion::sim tac2motion::rl)
target_compile_definitions(t2m_python_core PRIVATE
  T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The pure-Python part (the Gymnasium-style wrapper) next to _core.so.
file(GLOB T2M_PYTHON_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/tac2motion/*.py)
foreach(source ${T2M_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${T2M_PYTHON_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${source} ${T2M_PYTHON_DIR}/${name}
    DEPENDS ${source} COMMENT "python/tac2motion/${name}")
  list(APPEND T2M_PYTHON_COPIES ${T2M_PYTHON_DIR}/${name})
endforeach()
add_custom_target(t2m_python ALL DEPENDS ${T2M_PYTHON_COPIES} t2m_python_core)
set(T2M_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)

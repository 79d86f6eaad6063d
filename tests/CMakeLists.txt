include(GoogleTest)
# t2m_add_test(<name> <source>... LIBS <lib>...): one GoogleTest binary.
function(t2m_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(rl)
add_subdirectory(optimization)
add_subdirectory(hw)
add_subdirectory(apps)
add_subdirectory(fuzz)

# The notebooks run on the committed sample outputs so that they cannot rot.
find_program(JUPYTER_NBCONVERT jupyter-nbconvert)
if(JUPYTER_NBCONVERT)
  add_test(NAME notebooks_execute
    COMMAND ${CMAKE_COMMAND} -E env T2M_DATA=${PROJECT_SOURCE_DIR}/notebooks/sample
            T2M_FIGURES=${CMAKE_CURRENT_BINARY_DIR} PYDEVD_DISABLE_FILE_VALIDATION=1
            ${JUPYTER_NBCONVERT} --to notebook --execute
            --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks
            ${PROJECT_SOURCE_DIR}/notebooks/training_curves.ipynb
            ${PROJECT_SOURCE_DIR}/notebooks/comparison.ipynb
            ${PROJECT_SOURCE_DIR}/notebooks/gait.ipynb
            ${PROJECT_SOURCE_DIR}/notebooks/dds_latency.ipynb
            ${PROJECT_SOURCE_DIR}/notebooks/paper_table.ipynb)
  set_tests_properties(notebooks_execute PROPERTIES TIMEOUT 300)
else()
  message(WARNING "jupyter-nbconvert not found: the notebooks test is skipped (scripts/install-deps.sh installs it)")
endif()

# The Python API (python/), the TorchScript export and the examples, with
# Debian's interpreter (its numpy, torch and matplotlib).
if(T2M_PYTHON_MODULE_DIR)
  foreach(suite test_vector_env test_policy_and_evaluate test_examples)
    add_test(NAME python_${suite}
      COMMAND ${CMAKE_COMMAND} -E env
              PYTHONPATH=${T2M_PYTHON_MODULE_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/python
              T2M_BIN=$<TARGET_FILE:tac2motion> T2M_SOURCE_DIR=${PROJECT_SOURCE_DIR}
              /usr/bin/python3 -m unittest -v ${suite}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${suite} PROPERTIES TIMEOUT 600)
  endforeach()
else()
  message(WARNING "the Python module is not built: its tests are skipped (scripts/install-deps.sh installs pybind11-dev and python3-dev)")
endif()

# Every relative link of the docs resolves; docs/cli.md names every
# subcommand of `tac2motion --help`.
add_test(NAME docs_links_and_cli
  COMMAND ${CMAKE_COMMAND} -E env T2M_BIN=$<TARGET_FILE:tac2motion>
          T2M_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          /usr/bin/python3 -m unittest -v doc_links_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/docs)

# docs/config.md is generated from the field declarations: fails when stale
# (regenerate with `tac2motion config docs --out docs/config.md`).
add_test(NAME config_docs_current
  COMMAND sh -c "$<TARGET_FILE:tac2motion> config docs | diff -u ${PROJECT_SOURCE_DIR}/docs/config.md -")

# libFuzzer harnesses (clang, ASan + UBSan) for the parsers and the hand's
# command validation. The test is a 10-second smoke of each; the long runs
# are `bash benchmarks/fuzz.sh 600` (README, "Fuzzing").
find_program(CLANGXX_FUZZ clang++)
if(CLANGXX_FUZZ)
  add_test(NAME fuzz_smoke
    COMMAND ${CMAKE_COMMAND} -E env CXX_FUZZ=${CLANGXX_FUZZ}
            T2M_GENERATED=${CMAKE_BINARY_DIR}/sim/generated
            bash ${PROJECT_SOURCE_DIR}/benchmarks/fuzz.sh 10 ${CMAKE_CURRENT_BINARY_DIR}/runs)
  set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 900)
else()
  message(WARNING "clang++ not found: the fuzz smoke test is skipped (scripts/install-deps.sh installs clang)")
endif()

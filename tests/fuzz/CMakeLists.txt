# libFuzzer harnesses (docs/security.md, "Fuzzing"): each file defines LLVMFuzzerTestOneInput.
# - scripts/fuzz builds them with clang, -fsanitize=fuzzer plus ASan and UBSan (SDA_FUZZ=ON) and
#   runs each for a while on its seed corpus.
# - Every other build links each with replay_main.cc, which runs it on the same seeds and seeded
#   mutations of them: ctest's `fuzz` label, so that CI exercises every harness.
option(SDA_FUZZ "Build the fuzz harnesses for libFuzzer (clang only)" OFF)

# One encoded message of every wire type and two scene bundles: the seeds of wire and bundle.
add_executable(fuzz_seeds fuzz_seeds.cc)
target_link_libraries(fuzz_seeds PRIVATE sda::options sda::common_farm)
target_compile_definitions(fuzz_seeds PRIVATE SDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(SDA_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seeds COMMAND fuzz_seeds ${SDA_FUZZ_SEEDS})
set_tests_properties(fuzz_seeds PROPERTIES LABELS "fuzz;fast" FIXTURES_SETUP fuzz_seeds)

function(sda_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MUTATIONS" "SOURCES;LIBS;CORPUS" ${ARGN})
  if(SDA_FUZZ)
    add_executable(${name} ${ARG_SOURCES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${ARG_SOURCES} replay_main.cc)
    add_test(NAME ${name} COMMAND ${name} --mutations ${ARG_MUTATIONS} ${ARG_CORPUS})
    set_tests_properties(${name} PROPERTIES LABELS "fuzz;fast" FIXTURES_REQUIRED fuzz_seeds
                         ENVIRONMENT "LCM_DEFAULT_URL=memq://")
  endif()
  target_link_libraries(${name} PRIVATE sda::options ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE SDA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endfunction()

sda_add_fuzzer(fuzz_wire SOURCES fuzz_wire.cc LIBS sda::common_farm MUTATIONS 10000
               CORPUS ${SDA_FUZZ_SEEDS}/wire)
sda_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cc LIBS sda::common_scene MUTATIONS 200
               CORPUS ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/tests/data)
sda_add_fuzzer(fuzz_bundle SOURCES fuzz_bundle.cc LIBS sda::common_farm MUTATIONS 1000
               CORPUS ${SDA_FUZZ_SEEDS}/bundle)

# GoogleTest suites mirroring the source folders. Every test runs with LCM_DEFAULT_URL=memq://
# so that nothing can fall back to LCM's multicast default.
function(sda_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sda::options GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE SDA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                             SDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Discovery writes its properties out unquoted, so a list of labels would become one label
  # and a stray argument. One word instead, "coordinator-farm-fast": ctest -L takes a regular
  # expression, so `-L farm` and `-L fast` both find it.
  string(REPLACE ";" "-" labels "${ARG_LABELS}")
  # NO_PRETTY_VALUES: parameterised tests are named by their generator (…/simbody), without
  # gtest's "# GetParam() = 4-byte object <00-00 00-00>" after the name.
  gtest_discover_tests(${name}
    NO_PRETTY_VALUES
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "LCM_DEFAULT_URL=memq://" LABELS "${labels}"
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(smoke)
add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(coordinator)
add_subdirectory(fuzz)
add_subdirectory(tools)
add_subdirectory(apps)

add_test(NAME sda_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/sda_cli_test.sh $<TARGET_FILE:sda> ${PROJECT_SOURCE_DIR})
set_tests_properties(sda_cli PROPERTIES LABELS apps ENVIRONMENT "LCM_DEFAULT_URL=memq://")
add_test(NAME sda_experiment COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/sda_experiment_test.sh $<TARGET_FILE:sda> ${PROJECT_SOURCE_DIR})
set_tests_properties(sda_experiment PROPERTIES LABELS apps ENVIRONMENT "LCM_DEFAULT_URL=memq://")

# The plan page in Debian's headless Chromium (scripts/setup installs it and web/node_modules).
add_test(NAME plan_page_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_test.sh $<TARGET_FILE:sda> ${PROJECT_SOURCE_DIR})
set_tests_properties(plan_page_browser PROPERTIES LABELS "browser;apps" SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "LCM_DEFAULT_URL=memq://")

# Multi-process: a farm in a network namespace the test makes (needs root and iproute2; skipped otherwise).
add_test(NAME local_cluster COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/local_cluster_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(local_cluster PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400
                     ENVIRONMENT "SDA_BUILD_DIR=${PROJECT_BINARY_DIR}")
add_test(NAME farm_worker_killed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_kill_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_worker_killed PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400)
add_test(NAME farm_faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_faults_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_faults PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400)
add_test(NAME farm_engines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_engines_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_engines PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400)
add_test(NAME farm_piles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_piles_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_piles PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME farm_status COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_status_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_status PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400)
add_test(NAME farm_hardening COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/farm_hardening_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(farm_hardening PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400)
add_test(NAME spy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/spy_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(spy PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME service COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/service_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(service PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME netns_hosts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/netns_hosts_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(netns_hosts PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 400
                     ENVIRONMENT "SDA_BUILD_DIR=${PROJECT_BINARY_DIR}")

# The README's commands as typed (small sizes), its farm block in a namespace the test makes.
add_test(NAME readme_commands COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/readme_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_commands PROPERTIES LABELS "cluster;apps" SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT "LCM_DEFAULT_URL=memq://")

# Every repository path that README.md and docs/ name exists.
add_test(NAME docs_paths COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-docs)
set_tests_properties(docs_paths PROPERTIES LABELS docs)
# Every source file's tests can be found: a file of its name, or a line of tests/tested-elsewhere.txt.
add_test(NAME test_files COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-test-files)
set_tests_properties(test_files PROPERTIES LABELS "docs;fast")

# The Python package, through Debian's pytest, on the package the build laid out in build/python.
add_test(NAME python COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python PROPERTIES LABELS "apps;python" ENVIRONMENT
  "LCM_DEFAULT_URL=memq://;PYTHONPATH=${CMAKE_BINARY_DIR}/python;SDA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")


# One GoogleTest executable per test file: tests/<module>/test_<unit>.cpp builds
# test_<module>_<unit>, registered with ctest and labelled with its module.
# Tests that read ../shared/data find it through MINDER_SHARED_DATA and skip when it is absent.
include(GoogleTest)

add_library(minder_test_support INTERFACE)
target_include_directories(minder_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(minder_test_support INTERFACE
  MINDER_DEFAULT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  MINDER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  MINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(minder_test_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/test_*.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(unit ${source} NAME_WE)
    string(REGEX REPLACE "^test_" "" unit ${unit})
    set(target test_${name}_${unit})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE minder_test_support ${ARGN} GTest::gmock GTest::gtest_main)
    minder_warnings(${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${name} TIMEOUT 300)
  endforeach()
endfunction()

minder_test_module(core minder::core)
minder_test_module(hardware minder::hardware)
minder_test_module(api minder::api)
# The stream's subscribe message is an internal seam of api/src (the WebSocket session's parser).
target_include_directories(test_api_subscribe_message PRIVATE ${PROJECT_SOURCE_DIR}/api/src)
minder_test_module(server minder::server)
# The MQTT bridge against a real mosquitto broker; the tests' own client is libmosquitto too.
minder_test_module(mqtt minder::server Mosquitto::Mosquitto)
add_subdirectory(web)

# docs/configuration.md's reference tables are generated from server/config/schema/*.json.
add_test(NAME docs_config_reference COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/gen-config-reference.py --check)
set_tests_properties(docs_config_reference PROPERTIES LABELS docs TIMEOUT 60)

# Every minder-eval subcommand on a small input against its documented target (scripts/eval-ci.py
# defines the checks; docs/evaluation.md's "Checked in CI" tables are generated from their JSON in
# build/eval). Skipped (77) when a check's shared data is absent.
set(minder_eval_ci ${PROJECT_SOURCE_DIR}/scripts/eval-ci.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${minder_eval_ci})
execute_process(COMMAND python3 ${minder_eval_ci} list OUTPUT_VARIABLE minder_eval_checks
                COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "\n" ";" minder_eval_checks "${minder_eval_checks}")
add_test(NAME eval_coverage COMMAND python3 ${minder_eval_ci} coverage --eval $<TARGET_FILE:minder-eval>)
set_tests_properties(eval_coverage PROPERTIES LABELS eval TIMEOUT 60)
foreach(check IN LISTS minder_eval_checks)
  if(check)
    add_test(NAME eval_${check} COMMAND python3 ${minder_eval_ci} run ${check}
             --eval $<TARGET_FILE:minder-eval> --out ${CMAKE_BINARY_DIR}/eval)
    set_tests_properties(eval_${check} PROPERTIES LABELS eval SKIP_RETURN_CODE 77 TIMEOUT 600)
  endif()
endforeach()

# The replay tests inside the container image (docker/Dockerfile), with podman as root or with
# docker (scripts/container-replay-test.sh picks one); skipped (77) without either. It builds the image (tens of minutes on a loaded 2-core machine), so it
# also skips unless MINDER_CONTAINER_TESTS=1: `MINDER_CONTAINER_TESTS=1 ctest -L container`.
add_test(NAME container_replay COMMAND sh -c
  "[ \"$MINDER_CONTAINER_TESTS\" = 1 ] || { echo 'SKIP: set MINDER_CONTAINER_TESTS=1'; exit 77; }; exec bash ${PROJECT_SOURCE_DIR}/scripts/container-replay-test.sh")
set_tests_properties(container_replay PROPERTIES LABELS container SKIP_RETURN_CODE 77 TIMEOUT 5400 RUN_SERIAL TRUE)

# A short libFuzzer run of every fuzz target on its seed corpus (docs/fuzzing.md). The targets are
# built by clang in their own tree (scripts/fuzz.sh --build, which scripts/test.sh runs when clang
# can link libFuzzer); each test skips (77) when its target is not built there.
file(GLOB minder_fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
foreach(source IN LISTS minder_fuzz_sources)
  get_filename_component(target ${source} NAME_WE)
  add_test(NAME fuzz_${target} COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --smoke ${target} 25)
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()

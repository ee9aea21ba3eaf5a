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

# The tests' HTTP and WebSocket clients (support/http_client.hpp), compiled once: Beast's client
# templates cost about half a minute of compiling in every test file that instantiated them.
add_library(minder_test_http STATIC support/http_client.cpp)
target_link_libraries(minder_test_http PUBLIC minder_test_support Boost::headers nlohmann_json::nlohmann_json)
minder_warnings(minder_test_http)

# A test links the library it tests: the module's own (the arguments after its name), or, for a
# unit listed with minder_test_links, the libraries given there.
function(minder_test_links module)
  set(unit "")
  foreach(word IN LISTS ARGN)
    if(word MATCHES "^minder::")
      list(APPEND minder_test_links_${module}_${unit} ${word})
    else()
      set(unit ${word})
    endif()
    set(minder_test_links_${module}_${unit} ${minder_test_links_${module}_${unit}} PARENT_SCOPE)
  endforeach()
endfunction()

# --- Sanitizer trees (scripts/sanitizers.sh) ---------------------------------------------------
# minder_tests_<module> builds one module's test programs, so a sanitizer tree builds only what
# it runs; minder_tests_<module>_own only those that link just the module's own libraries (the
# arguments of minder_test_module, e.g. core's tests without the evaluation library, which brings
# the server's). ThreadSanitizer cannot see the synchronisation inside Debian's OpenCV (not
# instrumented): the hand-overs of its oneTBB thread pool, so every parallel_for_ would be
# reported as a race, and the first-use creation of its matrix-expression operations. Under
# -DMINDER_SANITIZE=thread the test programs that link OpenCV run its loops on the calling thread
# and create those operations before any thread starts (minder_opencv_under_tsan,
# support/opencv_under_tsan.cpp); our own threads, strands and locks are still checked.
# -----------------------------------------------------------------------------------------------

function(minder_test_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/test_*.cpp)
  add_custom_target(minder_tests_${name})
  add_custom_target(minder_tests_${name}_own)
  foreach(source IN LISTS sources)
    get_filename_component(unit ${source} NAME_WE)
    string(REGEX REPLACE "^test_" "" unit ${unit})
    set(target test_${name}_${unit})
    set(links ${ARGN})
    if(DEFINED minder_test_links_${name}_${unit})
      set(links ${minder_test_links_${name}_${unit}})
    endif()
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE minder_test_support ${links} GTest::gmock GTest::gtest_main)
    if(name MATCHES "^(server|mqtt)$")
      target_link_libraries(${target} PRIVATE minder_test_http)
    endif()
    minder_warnings(${target})
    if(NOT name MATCHES "^(common|hardware|api)$")
      minder_opencv_under_tsan(${target})
    endif()
    add_dependencies(minder_tests_${name} ${target})
    if(links STREQUAL ARGN)
      add_dependencies(minder_tests_${name}_own ${target})
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${name} TIMEOUT 300)
  endforeach()
endfunction()

# core's trackers, detection candidates and head pose are measured on the evaluation's synthetic
# scenes, simulated rooms, scores and baselines.
minder_test_links(core
  attention_pose minder::eval
  attention_stage minder::eval
  detect_candidates minder::eval
  people_benchmarks minder::eval
  people_clear_mot minder::eval
  people_free_space minder::eval
  people_scan_log minder::eval
  people_segments minder::eval
  people_simulated_scene minder::eval
  people_tracker minder::eval
  track_metrics minder::eval
  track_nearest_box_tracker minder::eval
  track_regression minder::eval
  track_synthetic_regression minder::eval
  track_synthetic_scene minder::eval)
minder_test_module(common minder::common)
minder_test_module(core minder::core)
minder_test_module(hardware minder::hardware)
minder_test_module(api minder::api minder::api_sessions)
# The server's libraries are tested on their own; the tests of the running application (its API,
# minderd's process) link the whole server. The eval tests run minder-eval.
minder_test_links(server
  section_reader minder::server_base
  enrolment_background minder::gallery
  gallery_store minder::gallery
  gallery_strangers minder::gallery
  image_header minder::gallery
  laser_people minder::people minder::eval
  person_identities minder::people
  body_evidence minder::people
  identity_doubt minder::people
  people_config minder::people
  people_service minder::people minder::eval
  stranger_book minder::gallery
  control_config minder::control
  control_loop minder::control
  control_target_picker minder::control
  sim_closed_loop minder::sim minder::control
  sim_direction_reversals minder::sim
  sim_follow_metrics minder::sim
  sim_scenarios minder::sim
  sim_world minder::sim
  sim_laser_legs minder::eval
  sim_clothing minder::sim
  config minder::config
  config_sections minder::config
  detector_config minder::config
  device_config minder::config
  gallery_recognition_config minder::config
  tracker_config minder::config
  pipeline_threads minder::pipeline
  frame_path minder::pipeline
  device_view minder::record
  recording_errors minder::record
  replay minder::record
  replay_expect minder::record
  recorded_gallery minder::record
  replay_robot minder::record
  session_recorder minder::record
  sim_golden minder::record
  eval_detection_buckets minder::eval
  eval_load_config minder::eval
  eval_load_mix minder::eval
  sim_follow_run minder::eval
  sim_follow_behind minder::eval)
minder_test_module(server minder::server)
# The MQTT bridge against a real mosquitto broker; the tests' own client is libmosquitto too.
minder_test_links(mqtt
  mqtt_config minder::config)
minder_test_module(mqtt minder::server Mosquitto::Mosquitto)
add_subdirectory(web)

# minder_tests_selection builds the targets listed in MINDER_TEST_SELECTION (a sanitizer tree's
# list, set by scripts/sanitizers.sh) as one goal, so make builds them in parallel: make takes the
# targets named on one command line one after another.
set(MINDER_TEST_SELECTION "" CACHE STRING "Targets that minder_tests_selection builds")
add_custom_target(minder_tests_selection)
if(MINDER_TEST_SELECTION)
  add_dependencies(minder_tests_selection ${MINDER_TEST_SELECTION})
endif()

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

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
minder_test_module(server minder::server)
# The MQTT bridge against a real mosquitto broker; the tests' own client is libmosquitto too.
minder_test_module(mqtt minder::server Mosquitto::Mosquitto)
add_subdirectory(web)

# The replay tests inside the container image (docker/Dockerfile), with podman as root or with
# docker (scripts/container-replay-test.sh picks one); skipped (77) without either. It builds the image (tens of minutes on a loaded 2-core machine), so it
# also skips unless MINDER_CONTAINER_TESTS=1: `MINDER_CONTAINER_TESTS=1 ctest -L container`.
add_test(NAME container_replay COMMAND sh -c
  "[ \"$MINDER_CONTAINER_TESTS\" = 1 ] || { echo 'SKIP: set MINDER_CONTAINER_TESTS=1'; exit 77; }; exec bash ${PROJECT_SOURCE_DIR}/scripts/container-replay-test.sh")
set_tests_properties(container_replay PROPERTIES LABELS container SKIP_RETURN_CODE 77 TIMEOUT 5400 RUN_SERIAL TRUE)

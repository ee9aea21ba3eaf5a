cmake_minimum_required(VERSION 3.25)
project(minder VERSION 0.1.0 DESCRIPTION "Eyes and reflexes for a person-following robot" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(CTest)
option(MINDER_BUILD_TESTS "Build the test suite" ${BUILD_TESTING})
option(MINDER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
set(MINDER_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address,undefined or thread")
option(MINDER_HW_TESTS "Build tests that need real hardware (ctest label hw)" OFF)
option(MINDER_FUZZ "Build the libFuzzer targets in fuzz/ (clang; see docs/fuzzing.md)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every third-party package is found once, here; folders link imported targets only.
find_package(Threads REQUIRED)
find_package(Boost 1.81 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect video face dnn tracking)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(dlib REQUIRED)
# SHA-256 for the API's token digests and fingerprints (libcrypto only, no TLS).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
# /metrics: only the core (registry, metric types, text serializer); its config also asks for the
# pull and push parts' dependencies, which the Debian package brings.
find_package(prometheus-cpp REQUIRED CONFIG)
# The MQTT bridge: libmosquitto's C API ships no CMake config; cmake/FindMosquitto.cmake wraps its
# pkg-config file.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Mosquitto 2.0 REQUIRED)
if(MINDER_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark QUIET)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/fuzzing.cmake)

add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(api)
add_subdirectory(server)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
if(MINDER_FUZZ)
  add_subdirectory(fuzz)
endif()
if(MINDER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# libFuzzer targets (-DMINDER_FUZZ=ON with clang; scripts/fuzz.sh configures build-fuzz/ and runs
# them). fuzz/<name>.cpp builds fuzz_<name>; its seed corpus is fuzz/corpus/<name>/ and
# tests/CMakeLists.txt runs each briefly on it (ctest label fuzz).
#
# What each target links is set here and nowhere else. Hardware and API code comes from their
# libraries. The server's code lives in one library, minder::server, which would have the whole
# server and all of core built under clang first; the server targets compile the server sources
# they exercise instead. When server/ is split into narrower libraries, each list below becomes the
# library that holds those sources.
add_library(minder_fuzz_image_header OBJECT ${PROJECT_SOURCE_DIR}/server/src/image_header.cpp)
target_include_directories(minder_fuzz_image_header PUBLIC ${PROJECT_SOURCE_DIR}/server/include)

add_library(minder_fuzz_recording OBJECT ${PROJECT_SOURCE_DIR}/server/src/replay/recording.cpp)
target_include_directories(minder_fuzz_recording PUBLIC ${PROJECT_SOURCE_DIR}/server/include)
target_link_libraries(minder_fuzz_recording PUBLIC minder::hardware nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)

# The config store, the schema and every section reader check_semantics() runs.
set(minder_fuzz_config_sources
  config/attention_config.cpp config/config_schema.cpp config/config_store.cpp config/detector_config.cpp
  config/mqtt_config.cpp config/recognition_config.cpp config/schema_validator.cpp config/section_reader.cpp
  config/semantic_checks.cpp config/tracker_config.cpp api_settings.cpp device_config.cpp
  sim/scenarios.cpp sim/sim_config.cpp sim/sim_frame_source.cpp sim/sim_rig.cpp sim/sim_robot.cpp sim/world.cpp)
list(TRANSFORM minder_fuzz_config_sources PREPEND ${PROJECT_SOURCE_DIR}/server/src/)
add_library(minder_fuzz_config OBJECT ${minder_fuzz_config_sources}
            ${CMAKE_BINARY_DIR}/server/generated/config_schema_fragments.cpp)
target_include_directories(minder_fuzz_config PUBLIC ${PROJECT_SOURCE_DIR}/server/include)
target_link_libraries(minder_fuzz_config PUBLIC minder::api minder::hardware minder::core minder::mqtt)
target_compile_definitions(minder_fuzz_config PRIVATE
  MINDER_SOURCE_WEB_ROOT="${PROJECT_SOURCE_DIR}/web" MINDER_INSTALLED_WEB_ROOT="${CMAKE_INSTALL_PREFIX}/share/minder/web")

add_custom_target(fuzz_all)
function(minder_fuzz_target name library)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  # The API targets reach two internal seams of api/src (request conversion, subscribe messages).
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/api/src)
  minder_warnings(fuzz_${name})
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

foreach(name visca visca_ip scip2 lms200 servo rflex)
  minder_fuzz_target(${name} minder::hardware)
endforeach()
foreach(name http_request percent_decode multipart ws_subscribe)
  minder_fuzz_target(${name} minder::api)
endforeach()
minder_fuzz_target(image_header minder_fuzz_image_header)
minder_fuzz_target(recording minder_fuzz_recording)
minder_fuzz_target(config minder_fuzz_config)

# libFuzzer targets (-DMINDER_FUZZ=ON with clang; scripts/fuzz.sh configures build-fuzz/ and runs
# them). fuzz/<name>.cpp builds fuzz_<name>; its seed corpus is fuzz/corpus/<name>/ and
# tests/CMakeLists.txt runs each briefly on it (ctest label fuzz).
#
# What each target links is set here and nowhere else: the narrowest library that holds the code
# it exercises (the image header reader is the gallery's, the recording reader the record
# library's, the config store, schema and section readers the config library's).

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
minder_fuzz_target(image_header minder::gallery)
minder_fuzz_target(recording minder::record)
minder_fuzz_target(config minder::config)

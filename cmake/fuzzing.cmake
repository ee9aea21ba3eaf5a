# -DMINDER_FUZZ=ON (clang only): every target is compiled with libFuzzer's coverage hooks and
# ASan+UBSan, and fuzz/ adds one libFuzzer executable per target (scripts/fuzz.sh drives it).
# UB aborts instead of printing and going on, so libFuzzer records it as a crash with its input.
if(MINDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MINDER_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(minder_fuzz_sanitizers address,undefined)
  add_compile_options(-fsanitize=fuzzer-no-link,${minder_fuzz_sanitizers} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=${minder_fuzz_sanitizers})
endif()

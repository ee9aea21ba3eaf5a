# -DMINDER_SANITIZE=address,undefined (or thread) instruments every target. Undefined behaviour
# aborts instead of printing and carrying on, so a UBSan report fails the test that caused it.
# The presets asan and tsan (CMakePresets.json) are the configurations scripts/sanitizers.sh runs.
if(MINDER_SANITIZE)
  add_compile_options(-fsanitize=${MINDER_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MINDER_SANITIZE})
  if(MINDER_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  # Under ASan's instrumentation GCC reports -Wmaybe-uninitialized where nothing is uninitialised
  # (libstdc++'s own std::regex automaton, included through core's headers); GCC's manual advises
  # against combining sanitizers with -Werror for this reason. The normal build keeps the warning.
  if(MINDER_SANITIZE MATCHES "address" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # GCC warns that TSan does not model std::atomic_thread_fence, which Boost.Asio's headers use
  # (fenced handler blocks, executor reference counts: chriskohlhoff/asio#1193, #1512); -Werror
  # would stop the build on Asio's code, not ours.
  if(MINDER_SANITIZE MATCHES "thread" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-tsan)
  endif()
endif()

# minder_opencv_under_tsan(<target>): in a ThreadSanitizer tree, links
# tests/support/opencv_under_tsan.cpp into a program that uses OpenCV (the test programs, and
# minderd and minder-eval, which tests start), so that the synchronisation inside Debian's OpenCV,
# which TSan cannot see, is not reported as races (that file says which); elsewhere it does nothing.
function(minder_opencv_under_tsan target)
  if(MINDER_SANITIZE MATCHES "thread")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/opencv_under_tsan.cpp)
  endif()
endfunction()

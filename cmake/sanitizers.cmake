# -DMINDER_SANITIZE=address,undefined (or thread) instruments every target. Undefined behaviour
# aborts instead of printing and carrying on, so a UBSan report fails the test that caused it.
# The presets asan and tsan (CMakePresets.json) are the configurations scripts/sanitizers.sh runs.
if(MINDER_SANITIZE)
  add_compile_options(-fsanitize=${MINDER_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MINDER_SANITIZE})
  if(MINDER_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

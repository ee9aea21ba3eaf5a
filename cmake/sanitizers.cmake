# -DMINDER_SANITIZE=address,undefined (or thread) instruments every target.
if(MINDER_SANITIZE)
  add_compile_options(-fsanitize=${MINDER_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MINDER_SANITIZE})
endif()

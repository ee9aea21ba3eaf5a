# minder_warnings(TARGET): the project's warning set for its own code. Third-party
# headers come in through imported targets as SYSTEM includes, so -Werror holds.
function(minder_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(MINDER_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

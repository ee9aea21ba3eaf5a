# minder::eval — the evaluation code: tracking scores, synthetic scenes and face photos, the
# nearest-box baseline, the closed-loop follow run on the simulated robot, and the helpers the
# subcommands share (command table, datasets, sequences).
file(GLOB_RECURSE minder_eval_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_eval STATIC ${minder_eval_sources})
add_library(minder::eval ALIAS minder_eval)
target_include_directories(minder_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_eval PUBLIC minder::sim minder::control minder::pipeline minder::config minder::core)
minder_warnings(minder_eval)

# minder-eval: one file per subcommand under commands/, each registering itself in the command
# table (include/minder/eval/command.hpp).
file(GLOB minder_eval_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(minder-eval ${minder_eval_commands})
target_link_libraries(minder-eval PRIVATE minder::eval minder::record minder::server)
minder_warnings(minder-eval)

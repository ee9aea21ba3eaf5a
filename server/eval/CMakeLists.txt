# minder::eval — the evaluation code: tracking scores, synthetic scenes and face photos, the
# nearest-box baseline, the closed-loop follow run on the simulated robot, and the helpers the
# subcommands share (command table, datasets, sequences).
minder_server_library(eval minder::sim minder::control minder::people minder::pipeline minder::config minder::core)

# minder-eval: one file per subcommand under commands/, each registering itself in the command
# table (include/minder/eval/command.hpp).
file(GLOB minder_eval_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(minder-eval ${minder_eval_commands})
target_link_libraries(minder-eval PRIVATE minder::eval minder::record minder::server)
minder_warnings(minder-eval)
minder_opencv_under_tsan(minder-eval)

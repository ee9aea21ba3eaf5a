# minder::record — recording a session (record/: the format, the recorder, the device view, the
# gallery snapshots) and replaying one through the pipeline and the control loop (replay/: reader,
# inputs, --expect).
minder_server_library(record minder::pipeline minder::control minder::config minder::hardware minder::core)
target_include_directories(minder_record PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

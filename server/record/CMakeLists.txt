# minder::record — recording a session (record/: the format, the recorder, the device view) and
# replaying one through the pipeline and the control loop (replay/: reader, inputs, --expect).
file(GLOB_RECURSE minder_record_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_record STATIC ${minder_record_sources})
add_library(minder::record ALIAS minder_record)
target_include_directories(minder_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_record PUBLIC minder::pipeline minder::control minder::config minder::hardware
                                           minder::core)
minder_warnings(minder_record)

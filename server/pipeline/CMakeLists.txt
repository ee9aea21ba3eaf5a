# minder::pipeline — the frame path: the perception pipeline built from its config sections,
# the perception loop and capture thread, track corrections, identity changes, per-stage
# statistics and the stream messages made from a frame's result.
file(GLOB minder_pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_pipeline STATIC ${minder_pipeline_sources})
add_library(minder::pipeline ALIAS minder_pipeline)
target_include_directories(minder_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_pipeline PUBLIC minder::config minder::gallery minder::server_base minder::core
                                             Boost::headers Threads::Threads)
minder_warnings(minder_pipeline)

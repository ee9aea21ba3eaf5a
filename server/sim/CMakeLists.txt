# minder::sim — the simulated robot: the room and its people, the rendered camera, the rig of
# device simulators, the scenarios, the household enrolled from rendered views, and the
# ground-truth follow scores.
file(GLOB minder_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_sim STATIC ${minder_sim_sources})
add_library(minder::sim ALIAS minder_sim)
target_include_directories(minder_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_sim PUBLIC minder::server_base minder::gallery minder::hardware minder::core)
minder_warnings(minder_sim)

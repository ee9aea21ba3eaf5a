# minder::control — from perception to motion: the target picker, the control loop over the
# devices (PTZ, wheels, laser, sonar), the `control` section's reader and the control routes.
file(GLOB minder_control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_control STATIC ${minder_control_sources})
add_library(minder::control ALIAS minder_control)
target_include_directories(minder_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_control PUBLIC minder::server_base minder::api minder::hardware minder::core)
minder_warnings(minder_control)

# The server's libraries, each in its own folder (<lib>/include/minder/..., <lib>/src/), listed
# bottom-up: each uses only libraries listed before it (docs/architecture.md).
# minder_server_library(<name> <dependency>...): minder_<name>, alias minder::<name>, from the
# folder's src/**/*.cpp, with its include/ as the public include path; the dependencies are public.
function(minder_server_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(minder_${name} STATIC ${sources})
  add_library(minder::${name} ALIAS minder_${name})
  target_include_directories(minder_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(minder_${name} PUBLIC ${ARGN})
  minder_warnings(minder_${name})
endfunction()

add_subdirectory(mqtt)
add_subdirectory(base)
add_subdirectory(gallery)
add_subdirectory(control)
add_subdirectory(people)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(pipeline)
add_subdirectory(record)

# minder::server, the composition root: the application (App), the routes, the metrics, the MQTT
# link, the event and audit logs, and minderd.
file(GLOB_RECURSE minder_server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The OpenAPI document (server/openapi/openapi.json, hand-written) is embedded into the binary.
set(minder_openapi_json ${CMAKE_CURRENT_SOURCE_DIR}/openapi/openapi.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${minder_openapi_json})
file(READ ${minder_openapi_json} minder_openapi_text)
set(minder_openapi_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/openapi_text.cpp)
file(CONFIGURE OUTPUT ${minder_openapi_cpp} CONTENT "// Generated from server/openapi/openapi.json by server/CMakeLists.txt. Do not edit.
#include <string_view>

namespace minder::server::detail {

std::string_view openapi_text() {
  return R\"minder_openapi(${minder_openapi_text})minder_openapi\";
}

}  // namespace minder::server::detail
" @ONLY)

add_library(minder_server STATIC ${minder_server_sources} ${minder_openapi_cpp})
add_library(minder::server ALIAS minder_server)
target_include_directories(minder_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_server PUBLIC minder::record minder::pipeline minder::config minder::people minder::control
                                           minder::sim minder::gallery minder::server_base
                                           minder::api minder::hardware minder::core minder::mqtt)
target_link_libraries(minder_server PRIVATE prometheus-cpp::core)
minder_warnings(minder_server)

add_executable(minderd main.cpp)
target_link_libraries(minderd PRIVATE minder::server)
minder_warnings(minderd)
minder_opencv_under_tsan(minderd)

# minder::eval and minder-eval sit on top: `minder-eval load` drives the whole application.
add_subdirectory(eval)

install(TARGETS minderd minder-eval RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION share/minder/web)

# The composition root: config, wiring, and the executables minderd and minder-eval.
add_subdirectory(mqtt)
file(GLOB_RECURSE minder_server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The config schema fragments (one per top-level key) are embedded into the binary. Each file is a
# configure dependency, so editing a fragment regenerates the embedded copy.
file(GLOB minder_schema_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/schema/*.json)
set(minder_schema_entries "")
foreach(fragment IN LISTS minder_schema_fragments)
  get_filename_component(key ${fragment} NAME_WE)
  file(READ ${fragment} text)
  string(APPEND minder_schema_entries "      {\"${key}\", R\"minder_schema(${text})minder_schema\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fragment})
endforeach()
set(minder_schema_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/config_schema_fragments.cpp)
file(CONFIGURE OUTPUT ${minder_schema_cpp} CONTENT "// Generated from server/config/schema/*.json by server/CMakeLists.txt. Do not edit.
#include <string_view>
#include <utility>
#include <vector>

namespace minder::server::detail {

const std::vector<std::pair<std::string_view, std::string_view>>& config_schema_fragments() {
  static const std::vector<std::pair<std::string_view, std::string_view>> fragments = {
${minder_schema_entries}  };
  return fragments;
}

}  // namespace minder::server::detail
" @ONLY)

# The OpenAPI document (server/openapi/openapi.json, hand-written) is embedded the same way.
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

add_library(minder_server STATIC ${minder_server_sources} ${minder_schema_cpp} ${minder_openapi_cpp})
add_library(minder::server ALIAS minder_server)
target_include_directories(minder_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_server PUBLIC minder::api minder::hardware minder::core minder::mqtt SQLite::SQLite3)
target_link_libraries(minder_server PRIVATE prometheus-cpp::core)
target_compile_definitions(minder_server PUBLIC MINDER_VERSION="${PROJECT_VERSION}")
target_compile_definitions(minder_server PRIVATE
  MINDER_SOURCE_WEB_ROOT="${PROJECT_SOURCE_DIR}/web"
  MINDER_INSTALLED_WEB_ROOT="${CMAKE_INSTALL_PREFIX}/share/minder/web")
minder_warnings(minder_server)

add_executable(minderd main.cpp)
target_link_libraries(minderd PRIVATE minder::server)
minder_warnings(minderd)

# minder-eval: one file per subcommand under eval/, each registering itself in the command table.
file(GLOB minder_eval_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp)
add_executable(minder-eval ${minder_eval_sources})
target_link_libraries(minder-eval PRIVATE minder::server)
minder_warnings(minder-eval)

install(TARGETS minderd minder-eval RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION share/minder/web)

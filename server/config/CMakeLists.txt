# minder::config — the config document: the schema (one fragment per top-level key in
# schema/<key>.json), its validator and defaults, the ConfigStore with its semantic checks, and
# the readers of the sections that are not one subsystem's own (detector, tracker, recognition,
# attention, devices, api and stream, mqtt).
# The config schema fragments (one per top-level key) are embedded into the binary. Each file is a
# configure dependency, so editing a fragment regenerates the embedded copy.
file(GLOB minder_schema_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema/*.json)
set(minder_schema_entries "")
foreach(fragment IN LISTS minder_schema_fragments)
  get_filename_component(key ${fragment} NAME_WE)
  file(READ ${fragment} text)
  string(APPEND minder_schema_entries "      {\"${key}\", R\"minder_schema(${text})minder_schema\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fragment})
endforeach()
set(minder_schema_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/config_schema_fragments.cpp)
file(CONFIGURE OUTPUT ${minder_schema_cpp} CONTENT "// Generated from server/config/schema/*.json by server/config/CMakeLists.txt. Do not edit.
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

minder_server_library(config minder::server_base minder::people minder::sim minder::gallery minder::api minder::hardware minder::mqtt minder::core)
target_sources(minder_config PRIVATE ${minder_schema_cpp})
target_compile_definitions(minder_config PRIVATE
  MINDER_SOURCE_WEB_ROOT="${PROJECT_SOURCE_DIR}/web"
  MINDER_INSTALLED_WEB_ROOT="${CMAKE_INSTALL_PREFIX}/share/minder/web")

# minder::server_base — what every server library shares: ConfigError (a bad key, named),
# SectionReader (the vocabulary of every config section's reader) and the log.
file(GLOB minder_server_base_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_server_base STATIC ${minder_server_base_sources})
add_library(minder::server_base ALIAS minder_server_base)
target_include_directories(minder_server_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_server_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(minder_server_base PUBLIC MINDER_VERSION="${PROJECT_VERSION}")
minder_warnings(minder_server_base)

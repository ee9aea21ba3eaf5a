# The composition root: config, wiring, and the executables minderd and minder-eval.
file(GLOB_RECURSE minder_server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_server STATIC ${minder_server_sources})
add_library(minder::server ALIAS minder_server)
target_include_directories(minder_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_server PUBLIC minder::api minder::hardware minder::core SQLite::SQLite3)
target_compile_definitions(minder_server PRIVATE
  MINDER_VERSION="${PROJECT_VERSION}"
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
target_compile_definitions(minder-eval PRIVATE MINDER_VERSION="${PROJECT_VERSION}")
minder_warnings(minder-eval)

install(TARGETS minderd minder-eval RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION share/minder/web)

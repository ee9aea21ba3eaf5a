# minder::api — Beast HTTP + WebSocket sessions, routing, JSON. Knows nothing of OpenCV or devices.
file(GLOB_RECURSE minder_api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_api STATIC ${minder_api_sources})
add_library(minder::api ALIAS minder_api)
target_include_directories(minder_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_api PUBLIC Boost::headers nlohmann_json::nlohmann_json Threads::Threads PRIVATE OpenSSL::Crypto)
minder_warnings(minder_api)

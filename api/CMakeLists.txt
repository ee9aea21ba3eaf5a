# minder::api — Beast HTTP + WebSocket sessions, routing, JSON. Knows nothing of OpenCV or devices.
file(GLOB_RECURSE minder_api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_api STATIC ${minder_api_sources})
add_library(minder::api ALIAS minder_api)
target_include_directories(minder_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_api PUBLIC minder::common Boost::headers nlohmann_json::nlohmann_json Threads::Threads PRIVATE OpenSSL::Crypto)
minder_warnings(minder_api)

# The session templates (src/*_session.hpp), for the unit tests that run them over Beast's test
# stream instead of a socket.
add_library(minder_api_sessions INTERFACE)
add_library(minder::api_sessions ALIAS minder_api_sessions)
target_include_directories(minder_api_sessions INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(minder_api_sessions INTERFACE minder_api)

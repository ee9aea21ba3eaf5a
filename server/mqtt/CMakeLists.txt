# The MQTT bridge (libmosquitto): stream messages to a broker, Home Assistant discovery, commands.
# Knows nothing of the server: minder_server feeds it stream messages and gives it hooks.
file(GLOB minder_mqtt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_mqtt STATIC ${minder_mqtt_sources})
add_library(minder::mqtt ALIAS minder_mqtt)
target_include_directories(minder_mqtt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_mqtt PUBLIC nlohmann_json::nlohmann_json PRIVATE Mosquitto::Mosquitto Threads::Threads)
minder_warnings(minder_mqtt)

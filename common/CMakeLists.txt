# minder::common — header-only utilities on the standard library alone, under every other
# library (core and api link it publicly): nothing here may use OpenCV, Asio, Beast or JSON.
add_library(minder_common INTERFACE)
add_library(minder::common ALIAS minder_common)
target_include_directories(minder_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_common INTERFACE Threads::Threads)

# minder::core — perception over OpenCV and Eigen. Value types in, value types out; no Asio.
# Sources are collected by glob so that each stage adds its files without touching this list.
file(GLOB_RECURSE minder_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_core STATIC ${minder_core_sources})
add_library(minder::core ALIAS minder_core)
target_include_directories(minder_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_core
  PUBLIC minder::common ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE dlib::dlib Threads::Threads)
minder_warnings(minder_core)

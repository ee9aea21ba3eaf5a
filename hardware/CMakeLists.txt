# minder::hardware — serial links (Boost.Asio), pure protocol codecs, drivers and device simulators.
# No OpenCV. Sources are collected by glob so each protocol adds files without editing this list.
file(GLOB_RECURSE minder_hardware_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_hardware STATIC ${minder_hardware_sources})
add_library(minder::hardware ALIAS minder_hardware)
target_include_directories(minder_hardware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_hardware PUBLIC Boost::headers Threads::Threads PRIVATE util)
minder_warnings(minder_hardware)

# minder-devsim: a device simulator on a pty, standalone (prints the path it serves).
add_executable(minder-devsim tools/devsim.cpp)
target_link_libraries(minder-devsim PRIVATE minder::hardware)
set_target_properties(minder-devsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
minder_warnings(minder-devsim)
install(TARGETS minder-devsim RUNTIME DESTINATION bin)

# Real-hardware tests: opt-in, labelled `hw`, never part of the default suite. They live outside
# tests/hardware/test_*.cpp so the default test glob does not pick them up.
if(MINDER_HW_TESTS AND MINDER_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_hardware_real ${PROJECT_SOURCE_DIR}/tests/hardware/real/test_real_devices.cpp)
  target_include_directories(test_hardware_real PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_hardware_real PRIVATE minder::hardware GTest::gtest_main)
  minder_warnings(test_hardware_real)
  gtest_discover_tests(test_hardware_real DISCOVERY_TIMEOUT 120 PROPERTIES LABELS hw TIMEOUT 120)
endif()

# minder::gallery — the people the robot knows: the SQLite gallery, enrolment from photos and
# tracks (owning "retrain after a change"), and the book of strangers.
file(GLOB minder_gallery_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(minder_gallery STATIC ${minder_gallery_sources})
add_library(minder::gallery ALIAS minder_gallery)
target_include_directories(minder_gallery PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(minder_gallery PUBLIC minder::server_base minder::core SQLite::SQLite3)
minder_warnings(minder_gallery)

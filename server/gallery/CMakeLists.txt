# minder::gallery — the people the robot knows: the SQLite gallery, enrolment from photos and
# tracks (owning "retrain after a change"), and the book of strangers.
minder_server_library(gallery minder::server_base minder::core SQLite::SQLite3)

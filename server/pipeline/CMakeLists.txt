# minder::pipeline — the frame path: the perception pipeline built from its config sections,
# the perception loop and capture thread, track corrections, identity changes, per-stage
# statistics and the stream messages made from a frame's result.
minder_server_library(pipeline minder::config minder::gallery minder::server_base minder::core Boost::headers Threads::Threads)

# minder::people — people in the laser scan as the server runs them: core's person tracker on
# every scan of the configured laser, on its own strand; each person given the identity of the
# face track at its bearing (camera model and PTZ pan) and keeping it while the face is away; the
# `people` section's reader, the `persons` stream message and the /api/v1/persons routes.
minder_server_library(people minder::pipeline minder::control minder::server_base minder::api minder::hardware minder::core)

# minder::control — from perception to motion: the target picker, the control loop over the
# devices (PTZ, wheels, laser, sonar), the `control` section's reader and the control routes.
minder_server_library(control minder::server_base minder::api minder::hardware minder::core)

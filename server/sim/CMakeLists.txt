# minder::sim — the simulated robot: the room and its people, the rendered camera, the rig of
# device simulators, the scenarios, the household enrolled from rendered views, and the
# ground-truth follow scores.
minder_server_library(sim minder::server_base minder::gallery minder::hardware minder::core)

# minder::config — the config document: the schema's validator and defaults (the schema itself,
# server/config/schema/<key>.json, is embedded by minder::server_base), the ConfigStore, and the readers of the sections that are not one subsystem's own (detector, tracker, recognition,
# attention, devices, api and stream, source, mqtt; log_level and data_dir in read_config itself).
minder_server_library(config minder::server_base minder::people minder::sim minder::gallery minder::api minder::hardware minder::mqtt minder::core)
target_compile_definitions(minder_config PRIVATE
  MINDER_SOURCE_WEB_ROOT="${PROJECT_SOURCE_DIR}/web"
  MINDER_INSTALLED_WEB_ROOT="${CMAKE_INSTALL_PREFIX}/share/minder/web")

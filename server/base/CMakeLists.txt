# minder::server_base — what every server library shares: ConfigError (a bad key, named),
# SectionReader (the vocabulary of every config section's reader) and the log.
minder_server_library(server_base nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(minder_server_base PUBLIC MINDER_VERSION="${PROJECT_VERSION}")

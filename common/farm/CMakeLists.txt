# The farm's transports: Job and Outcome to and from the LCM types (validated), the LCM bus, the
# ZeroMQ context and scene bundles. Only farm code links it, so only farm code sees generated types.
add_library(sda_common_farm control_plane.cc farm_key.cc lcm_bus.cc message_seal.cc scene_bundle.cc service_plane.cc wire.cc wire_schema.cc zap_handler.cc zmq_context.cc)
add_library(sda::common_farm ALIAS sda_common_farm)
target_link_libraries(sda_common_farm PUBLIC sda::common_search sda::lcmtypes cppzmq PRIVATE sda::options PkgConfig::SODIUM)

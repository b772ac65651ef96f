sda_add_test(common_test
  SOURCES
    costs/costs_test.cc
    costs/swept_volume_test.cc
    geometry/convex_overlap_test.cc
    geometry/pose_test.cc
    scene/depenetration_test.cc
    scene/drop_cost_test.cc
    scene/mass_properties_test.cc
    scene/scene_checks_test.cc
    scene/scene_writer_test.cc
    scene/scene_limits_test.cc
    scene/scene_loader_test.cc
  LIBS sda::common_scene
  LABELS common fast)

# Robust planning's sampling, over a synthetic simulator: no physics engine.
sda_add_test(common_search_test
  SOURCES search/events_test.cc search/sampling_simulator_test.cc search/virtual_farm_dispatcher_test.cc
    util/enum_names_test.cc
  LIBS sda::common_search
  LABELS common fast)

sda_add_test(wire_test
  SOURCES farm/control_plane_test.cc farm/farm_key_test.cc farm/scene_bundle_test.cc farm/service_plane_test.cc
          farm/wire_test.cc farm/wire_schema_test.cc
  LIBS sda::common_farm
  LABELS common farm fast)

# Scenes from SDFormat worlds and URDF files: libsdformat and urdfdom on tests/data/import.
sda_add_test(scene_import_test
  SOURCES scene_import/scene_import_test.cc
  LIBS sda::common_scene_import
  LABELS common fast)

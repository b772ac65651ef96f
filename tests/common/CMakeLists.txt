sda_add_test(common_test
  SOURCES
    convex_overlap_test.cc
    costs_test.cc
    pose_test.cc
    sampling_simulator_test.cc
    scene_loader_test.cc
    swept_volume_test.cc
  LIBS sda::common
  LABELS common)

sda_add_test(wire_test
  SOURCES wire_test.cc
  LIBS sda::wire
  LABELS common)

# One small test per dependency, so that later work starts from a base known to link.
sda_add_test(smoke_test
  SOURCES
    assimp_smoke_test.cc
    cgal_smoke_test.cc
    lcm_smoke_test.cc
    simbody_smoke_test.cc
    zmq_smoke_test.cc
  LIBS sda::common_scene sda::lcmtypes SimTKsimbody SimTKmath SimTKcommon cppzmq assimp::assimp CGAL::CGAL
  LABELS smoke fast)

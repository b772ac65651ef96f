// Tests common/scene/scene_loader.h: a valid scene's contents, and every class of error it reports.
#include "common/scene/scene_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/scene/scene_error.h"

namespace sda {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kHeader = R"(name: test-scene
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
)";

std::string with_objects(const std::string& objects) { return kHeader + "objects:\n" + objects; }

const std::string kOneBox = "  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1.0, pose: {xyz: [0, 0, 0.1]}}\n";

Scene parse(const std::string& text) { return parse_scene(text, "inline.yaml", SDA_TEST_DATA_DIR); }

// The full error text of a scene expected to fail.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "scene loaded although it should not have:\n" << text;
  return "";
}

TEST(SceneLoader, ValidSceneLoadsWithDefaults) {
  const Scene s = parse(with_objects(kOneBox + R"(  - name: can
    cylinder: {radius: 0.04, length: 0.12}
    mass: 0.4
    pose: {xyz: [0.5, 0, 0.06], rpy_deg: [0, 0, 90]}
    friction: 0.3
)"));
  EXPECT_EQ(s.name, "test-scene");
  EXPECT_EQ(s.source, "inline.yaml");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "a");
  EXPECT_EQ(s.objects[0].friction, kDefaultFriction);
  EXPECT_EQ(s.objects[1].friction, 0.3);
  EXPECT_NEAR(s.objects[1].pose.orientation.angularDistance(Eigen::Quaterniond::Identity()), M_PI / 2, 1e-12);
  EXPECT_TRUE(std::holds_alternative<CylinderShape>(s.objects[1].shape));
  EXPECT_EQ(s.planner.cost, CostKind::weighted_swept_volume);
  EXPECT_EQ(s.planner.weights, kPaperPoseWeights);
  EXPECT_EQ(s.planner.threshold, 2.0);
  EXPECT_EQ(s.gripper.speed, 0.25);
  EXPECT_EQ(s.gripper.force_limit, 250);
  EXPECT_EQ(s.object_index("can"), 1);
  EXPECT_EQ(s.object_index("nope"), -1);
}

TEST(SceneLoader, PlannerAndGripperOverrides) {
  const Scene s = parse(with_objects(kOneBox) + R"(gripper: {box: {size: [0.05, 0.2, 0.1]}, speed: 0.1, force_limit: 80}
planner: {cost: path_length, weights: [1, 1, 3, 1, 1, 1], threshold: 0.05}
)");
  EXPECT_EQ(s.planner.cost, CostKind::path_length);
  EXPECT_EQ(s.planner.weights[2], 3.0);
  EXPECT_EQ(s.planner.threshold, 0.05);
  EXPECT_EQ(s.gripper.speed, 0.1);
  EXPECT_EQ(s.gripper.box.size.y(), 0.2);
  EXPECT_EQ(s.gripper.force_limit, 80);
}

TEST(SceneLoader, DropsAndFragilityLoadAndAreChecked) {
  const Scene defaults = parse(with_objects(kOneBox));
  EXPECT_EQ(defaults.objects[0].fragility, 1.0);
  EXPECT_FALSE(defaults.drops.floor);  // the workspace's bottom
  EXPECT_EQ(defaults.drops.reference_energy, 9.81);
  const Scene s = parse(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, fragility: 4, "
                                     "pose: {xyz: [0, 0, 0.1]}}\n") +
                        "drops: {floor: -0.8, reference_energy: 20}\n");
  EXPECT_EQ(s.objects[0].fragility, 4.0);
  EXPECT_EQ(s.drops.floor, -0.8);
  EXPECT_EQ(s.drops.reference_energy, 20.0);
  // Below 1 a fall would cost less than the step it saves, and the search's bound would cut
  // orders that belong in the plan: refused, with the reason's range.
  EXPECT_THAT(error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, fragility: 0.5, "
                                    "pose: {xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0].fragility: must be in [1, 1e+06] (got 0.5)"));
  EXPECT_THAT(error_of(with_objects(kOneBox) + "drops: {reference_energy: 0}\n"),
              HasSubstr("drops.reference_energy: must be in"));
  EXPECT_THAT(error_of(with_objects(kOneBox) + "drops: {height: 2}\n"), HasSubstr("drops.height: unknown key"));
}

TEST(SceneLoader, TheSettingsASceneWasSettledUnderAreKeptAndEachBadOneNamed) {
  EXPECT_TRUE(parse(with_objects(kOneBox)).settled_settings.empty());
  const Scene s = parse("settled_settings: {point_contact: 1, point_spacing_m: 0.0125}\n" + with_objects(kOneBox));
  ASSERT_EQ(s.settled_settings.size(), 2u);
  EXPECT_EQ(s.settled_settings[0], (std::pair<std::string, double>("point_contact", 1)));
  EXPECT_EQ(s.settled_settings[1].second, 0.0125);
  EXPECT_THAT(error_of("settled_settings: [point_contact]\n" + with_objects(kOneBox)),
              HasSubstr("inline.yaml:1: settled_settings: must be a map of simulation settings to numbers"));
  EXPECT_THAT(error_of("settled_settings: {Point-Contact: 1}\n" + with_objects(kOneBox)),
              HasSubstr("settled_settings: 'Point-Contact' is not a setting name"));
  EXPECT_THAT(error_of("settled_settings: {point_contact: yes}\n" + with_objects(kOneBox)),
              HasSubstr("settled_settings.point_contact"));
}

TEST(SceneLoader, TheEngineASceneWasSettledWithIsKeptAndChecked) {
  EXPECT_EQ(parse(with_objects(kOneBox)).settled_with, "");  // not said
  EXPECT_EQ(parse("settled_with: mujoco\n" + with_objects(kOneBox)).settled_with, "mujoco");
  EXPECT_EQ(parse("settled_with: simbody\n" + with_objects(kOneBox)).settled_with, "simbody");
  EXPECT_THAT(error_of("settled_with: bullet\n" + with_objects(kOneBox)),
              HasSubstr("inline.yaml:1: settled_with: 'bullet' is not an engine (simbody, mujoco)"));
}

TEST(SceneLoader, QuaternionPosesAreNormalised) {
  const Scene s =
      parse(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1], "
                         "quat_wxyz: [2, 0, 0, 0]}}\n"));
  EXPECT_NEAR(s.objects[0].pose.orientation.norm(), 1.0, 1e-15);
}

TEST(SceneLoader, UnknownKeysAreNamedWithTheirLine) {
  const std::string e = error_of(with_objects(R"(  - name: a
    box: {size: [0.2, 0.2, 0.2]}
    mass: 1.0
    colour: red
    pose: {xyz: [0, 0, 0.1]}
)") + "extra_top: 1\n");
  EXPECT_THAT(e, HasSubstr("inline.yaml:10: objects[0].colour: unknown key"));
  EXPECT_THAT(e, HasSubstr("extra_top: unknown key"));
}

TEST(SceneLoader, MissingValues) {
  EXPECT_THAT(error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0].mass: missing"));
  EXPECT_THAT(error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1}\n")),
              HasSubstr("objects[0].pose: missing"));
  EXPECT_THAT(error_of(with_objects("  - {name: a, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0]: needs exactly one shape"));
  EXPECT_THAT(error_of("name: x\nobjects: []\n"), AllOf(HasSubstr("workspace: missing"), HasSubstr("access: missing"),
                                                        HasSubstr("objects: must hold at least one object")));
}

TEST(SceneLoader, WronglyTypedValues) {
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: heavy, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].mass: must be a number"));
  EXPECT_THAT(error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0].box.size: must be a list of 3 numbers"));
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n") +
               "planner: {cost: volume}\n"),
      HasSubstr("planner.cost: unknown cost 'volume'"));
  EXPECT_THAT(error_of("- just\n- a list\n"), HasSubstr("must be a map of keys"));
}

TEST(SceneLoader, NanAndInfinityAreRejected) {
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, .nan, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].box.size[1]: must be finite"));
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: .inf, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].mass: must be finite"));
}

TEST(SceneLoader, NonPositiveSizesAndMasses) {
  EXPECT_THAT(error_of(with_objects("  - {name: a, box: {size: [0.2, 0, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0].box.size[1]: must be in [0.001, 10] m (got 0)"));
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: -2, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].mass: must be in [0.001, 10000] kg (got -2)"));
  EXPECT_THAT(
      error_of(with_objects("  - {name: c, cylinder: {radius: 0, length: 0.1}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].cylinder.radius: must be in [0.001, 10] m (got 0)"));
  EXPECT_THAT(error_of(with_objects(kOneBox) + "gripper: {speed: 0}\n"), HasSubstr("gripper.speed: must be in"));
  EXPECT_THAT(error_of(with_objects(kOneBox) + "gripper: {force_limit: -5}\n"),
              HasSubstr("gripper.force_limit: must be in [1, 1e+06] N (got -5)"));
}

TEST(SceneLoader, DuplicateNames) {
  EXPECT_THAT(
      error_of(with_objects(kOneBox + "  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.5, 0, "
                                      "0.1]}}\n")),
      HasSubstr("objects[1].name: duplicate name 'a'"));
  EXPECT_THAT(
      error_of(with_objects("  - {name: floor, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("duplicate name 'floor'"));
}

std::string mesh_object(const std::string& file, const std::string& extra = "") {
  return with_objects("  - {name: m, mesh: {file: " + file + extra + "}, mass: 1, pose: {xyz: [0, 0, 0.5]}}\n");
}

TEST(SceneLoader, MeshObjectsLoadFromEveryFormat) {
  for (const char* file : {"unit_cube.stl", "unit_cube.obj", "unit_cube.ply"}) {
    const Scene s = parse(mesh_object(file, ", scale: 0.5"));
    const auto& m = std::get<MeshShape>(s.objects[0].shape);
    EXPECT_NEAR(volume(s.objects[0].shape), 0.125, 1e-9) << file;  // (0.5 m)³
    EXPECT_EQ(m.file, file);
  }
}

TEST(SceneLoader, InsideOutMeshesAreTurnedRightWayRound) {
  const Scene s = parse(mesh_object("inside_out_cube.obj", ", scale: 0.5"));
  EXPECT_NEAR(volume(s.objects[0].shape), 0.125, 1e-9);
}

TEST(SceneLoader, BrokenMeshesAreNamed) {
  EXPECT_THAT(error_of(mesh_object("no_such_file.stl")),
              AllOf(HasSubstr("objects[0].mesh.file"), HasSubstr("no_such_file.stl does not exist")));
  EXPECT_THAT(error_of(mesh_object("empty.obj")), HasSubstr("objects[0].mesh.file: mesh file"));
  EXPECT_THAT(error_of(mesh_object("open_cube.obj")), HasSubstr("mesh is not closed"));
  EXPECT_THAT(error_of(mesh_object("flat_square.obj")), HasSubstr("mesh is degenerate"));
}

TEST(SceneLoader, MeshFrameMovesToTheVolumeCentroid) {
  // A unit cube spanning 0..1 in the file: its centroid (0.5, 0.5, 0.5), turned by yaw 90°,
  // lands at the file origin's pose + Rz(90°)·(0.5, 0.5, 0.5) = + (−0.5, 0.5, 0.5).
  const auto dir = std::filesystem::temp_directory_path() / "sda_scene_loader_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "corner_cube.obj");
    for (int i = 0; i < 8; ++i) f << "v " << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
    f << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  }
  const std::string text = kHeader + R"(objects:
  - {name: m, mesh: {file: corner_cube.obj, scale: 0.2}, mass: 1, pose: {xyz: [0.3, 0, 0], rpy_deg: [0, 0, 90]}}
)";
  const Scene s = parse_scene(text, "inline.yaml", dir);
  EXPECT_TRUE(s.objects[0].pose.position.isApprox(Eigen::Vector3d(0.3 - 0.1, 0.1, 0.1), 1e-12))
      << s.objects[0].pose.position.transpose();
  std::filesystem::remove_all(dir);
}

TEST(SceneLoader, ObjectsIntersectingEachOther) {
  // Two 0.2 m cubes with centres 0.15 apart overlap by 0.05 m, beyond the 2 mm tolerance.
  EXPECT_THAT(
      error_of(with_objects(kOneBox + "  - {name: b, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.15, 0, "
                                      "0.1]}}\n")),
      AllOf(HasSubstr("inline.yaml:7: objects[0]: 'a' overlaps object 'b' by 50.0 mm")));
  // 1 mm of overlap is within the tolerance: perception is never exact.
  EXPECT_NO_THROW(
      parse(with_objects(kOneBox + "  - {name: b, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.199, 0, "
                                   "0.1]}}\n")));
}

TEST(SceneLoader, ObjectsIntersectingTheEnvironment) {
  // Centre 0.08 above the floor, half-height 0.1: 20 mm into it.
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.08]}}\n")),
      HasSubstr("'a' overlaps environment part 'floor' by 20.0 mm"));
  const std::string wall = R"(name: walled
environment:
  - {name: wall, box: {size: [0.1, 2, 2]}, pose: {xyz: [0.5, 0, 1]}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.37, 0, 0.1]}}
)";
  // The wall's face is at x = 0.45, the box reaches 0.47.
  EXPECT_THAT(error_of(wall), HasSubstr("'a' overlaps environment part 'wall' by 20.0 mm"));
}

TEST(SceneLoader, ObjectsInsideOrCuttingAnEnvironmentMesh) {
  const std::string shelf = R"(name: shelf
environment:
  - {name: board, mesh: {file: unit_cube.obj, scale: 0.5}, pose: {xyz: [0, 0, 0.25]}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
)";
  // Resting on the 0.5 m block's top face (z = 0.5) is fine.
  EXPECT_NO_THROW(parse(shelf + "  - {name: a, box: {size: [0.1, 0.1, 0.1]}, mass: 1, pose: {xyz: [0, 0, 0.55]}}\n"));
  // Sunk 30 mm into it.
  EXPECT_THAT(error_of(shelf + "  - {name: a, box: {size: [0.1, 0.1, 0.1]}, mass: 1, pose: {xyz: [0, 0, 0.52]}}\n"),
              HasSubstr("overlaps environment part 'board' by 30.0 mm"));
  // Wholly inside, touching no triangle.
  EXPECT_THAT(error_of(shelf + "  - {name: a, box: {size: [0.1, 0.1, 0.1]}, mass: 1, pose: {xyz: [0, 0, 0.25]}}\n"),
              HasSubstr("'a' lies inside environment part 'board'"));
}

TEST(SceneLoader, ObjectsOutsideTheWorkspace) {
  EXPECT_THAT(
      error_of(with_objects("  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.95, 0, 0.1]}}\n")),
      HasSubstr("'a' reaches 50.0 mm outside the workspace"));
}

TEST(SceneLoader, EveryProblemIsReportedAtOnce) {
  try {
    parse(with_objects("  - {name: a, box: {size: [0.2, 0.2, -1]}, mass: 0, pose: {xyz: [0, 0, 0.1]}, wheels: 4}\n"));
    FAIL() << "should not load";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.problems().size(), 3u) << e.what();
    for (const auto& p : e.problems()) EXPECT_EQ(p.file, "inline.yaml");
  }
}

TEST(SceneLoader, NotYamlAndUnreadableFiles) {
  EXPECT_THAT(error_of("name: [unclosed\n"), HasSubstr("inline.yaml:2: not valid YAML"));
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scene.yaml: cannot be read"));
  }
}

TEST(SceneLoader, ShippedExampleScenesLoad) {
  const Scene s = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  EXPECT_EQ(s.objects.size(), 3u);
}

}  // namespace
}  // namespace sda

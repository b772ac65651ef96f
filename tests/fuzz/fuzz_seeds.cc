// Writes the fuzz harnesses' binary seeds into DIR: DIR/wire/<type>.bin (fuzz_wire's type byte,
// then one well-formed message) and DIR/bundle/*.bin (encoded scene bundles, one with a mesh).
//   fuzz_seeds DIR
#include <filesystem>
#include <fstream>
#include <iostream>

#include "common/farm/service_plane.h"
#include "common/farm/wire.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/util/text_file.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace fs = std::filesystem;
using namespace sda;

namespace {

void write(const fs::path& file, const std::vector<std::uint8_t>& bytes, int type = -1) {
  std::ofstream out(file, std::ios::binary);
  if (type >= 0) out.put(static_cast<char>(type));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir / "wire");
  fs::create_directories(dir / "bundle");
  const fs::path scene_file = fs::path(SDA_SOURCE_DIR) / "scenes/examples/three_cartons.yaml";
  const Scene scene = load_scene(scene_file);
  const WireHeader header{"sda", "plan", 1, 2};

  Job job;
  job.id = 7;
  job.configuration = perceived_configuration(scene);
  job.active = job.configuration.objects[1];
  write(dir / "wire/job.bin", encode(to_wire(job, header, "hash")), 0);
  Outcome outcome;
  outcome.job_id = 7;
  outcome.child = without(job.configuration, job.active);
  outcome.costs = {0.01, 0.02, 1.5, 1.6};
  outcome.message = "seed";
  write(dir / "wire/outcome.bin", encode(to_wire(outcome, header, "w")), 1);
  const SceneBundle bundle = bundle_scene(scene_file, scene);
  write(dir / "wire/scene_blob.bin", encode(to_wire(bundle, header)), 2);
  work_request_t request{};
  request.farm_id = "sda";
  request.engine = "simbody";
  request.jobs = {1, 2, 3};
  request.num_jobs = 3;
  write(dir / "wire/work_request.bin", encode(request), 3);
  heartbeat_t beat{};
  beat.farm_id = "sda";
  beat.work_endpoint = "tcp://127.0.0.1:5555";
  write(dir / "wire/heartbeat.bin", encode(beat), 4);
  bound_t bound{};
  bound.farm_id = "sda";
  write(dir / "wire/bound.bin", encode(bound), 5);
  cache_entry_t entry{};
  entry.configuration = to_wire(job.configuration);
  entry.outcome = to_wire(outcome, header, "w");
  write(dir / "wire/cache_entry.bin", encode(entry), 6);
  plan_summary_t summary{};
  summary.num_steps = 2;
  summary.object_names = {"a", "b"};
  summary.objects = {0, 1};
  summary.step_costs = {1.5, 0};
  write(dir / "wire/plan_summary.bin", encode(summary), 7);
  write(dir / "wire/progress.bin", encode(progress_t{}), 8);
  PlanRequest ask;
  ask.header = header;
  ask.client_id = "c";
  ask.scene_hash = bundle.hash;
  ask.scene = bundle;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    ask.perceived.emplace_back(scene.objects[i].name, scene.objects[i].pose);
  ask.policy = "sda";
  write(dir / "wire/plan_request.bin", encode_request(ask), 9);
  PlanReply reply;
  reply.header = header;
  reply.status = PlanReply::Status::planned;
  reply.choices = {{"top", 1.0, "access"}, {"middle", INFINITY, "top"}};
  reply.order = {{"top", 1.0}, {"middle", NAN}};
  reply.left = {{"middle", "gripper_blocked", "250 N"}};
  write(dir / "wire/plan_reply.bin", encode_reply(reply), 10);

  write(dir / "bundle/three_cartons.bin", encode(to_wire(bundle, header)));
  SceneBundle mesh;
  mesh.name = "mesh.yaml";
  mesh.yaml = R"(name: mesh
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: m, mesh: {file: meshes/cube.obj, scale: 0.2}, mass: 1, pose: {xyz: [0, 0, 0.1]}}
)";
  mesh.files = {{"meshes/cube.obj", read_text_file(fs::path(SDA_SOURCE_DIR) / "tests/data/unit_cube.obj")}};
  mesh.hash = content_hash(mesh);
  write(dir / "bundle/mesh.bin", encode(to_wire(mesh, header)));
  std::cout << "fuzz seeds written to " << dir << "\n";
  return 0;
}

#include "common/farm/scene_bundle.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "common/scene/scene_limits.h"
#include "common/scene/scene_loader.h"
#include "common/util/relative_path.h"
#include "common/util/text_file.h"

namespace sda {
namespace {

void add_mesh(const MeshShape& mesh, std::set<std::string>& files) { files.insert(mesh.file); }

}  // namespace

std::string content_hash(const SceneBundle& bundle) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
    h = (h ^ 0xff) * 1099511628211ULL;  // separator, so that "ab"+"c" ≠ "a"+"bc"
  };
  mix(bundle.name);
  mix(bundle.yaml);
  for (const auto& [path, bytes] : bundle.files) {
    mix(path);
    mix(bytes);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

SceneBundle bundle_scene(const std::filesystem::path& scene_file, const Scene& scene) {
  SceneBundle b;
  b.name = scene_file.filename().string();
  b.yaml = read_text_file(scene_file);
  std::set<std::string> files;
  for (const auto& o : scene.objects)
    if (const auto* m = std::get_if<MeshShape>(&o.shape)) add_mesh(*m, files);
  for (const auto& part : scene.environment)
    if (const auto* m = std::get_if<MeshShape>(&part.geometry)) add_mesh(*m, files);
  for (const auto& f : files) b.files.emplace_back(f, read_text_file(scene_file.parent_path() / f));
  b.hash = content_hash(b);
  return b;
}

namespace {

void check_caps(const SceneBundle& bundle) {
  const std::string what = "scene bundle " + bundle.hash + ": ";
  if (bundle.yaml.size() > kMaxBundleYamlBytes)
    throw std::runtime_error(what + "scene file of " + std::to_string(bundle.yaml.size()) + " bytes, more than " +
                             std::to_string(kMaxBundleYamlBytes));
  if (bundle.files.size() > kMaxBundleFiles)
    throw std::runtime_error(what + std::to_string(bundle.files.size()) + " files, more than " +
                             std::to_string(kMaxBundleFiles));
  std::size_t total = bundle.yaml.size();
  for (const auto& [path, bytes] : bundle.files) {
    if (bytes.size() > kMaxMeshFileBytes)
      throw std::runtime_error(what + "'" + path + "' of " + std::to_string(bytes.size()) + " bytes, more than " +
                               std::to_string(kMaxMeshFileBytes));
    total += bytes.size();
  }
  if (total > kMaxBundleBytes)
    throw std::runtime_error(what + std::to_string(total) + " bytes in all, more than " +
                             std::to_string(kMaxBundleBytes));
}

// Removes a staging folder on every way out, unless it was renamed into place.
class StagingFolder {
 public:
  explicit StagingFolder(std::filesystem::path path) : path_(std::move(path)) {
    std::filesystem::create_directories(path_);
  }
  ~StagingFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

Scene unpack_scene(const SceneBundle& bundle, const std::filesystem::path& dir) {
  check_caps(bundle);
  if (content_hash(bundle) != bundle.hash)
    throw std::runtime_error("scene bundle " + bundle.hash + ": content does not match its hash");
  if (!stays_inside(bundle.name)) throw std::runtime_error("scene bundle: unsafe scene name '" + bundle.name + "'");
  const std::filesystem::path root = dir / bundle.hash;
  if (!std::filesystem::exists(root)) {
    // Several workers may unpack the same bundle at once: each writes a folder of its own and
    // renames it into place, so that nobody ever reads a half-written file.
    static std::atomic<unsigned> counter{0};
    const StagingFolder staging(dir /
                                (bundle.hash + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)));
    auto write = [&](const std::string& relative, const std::string& bytes) {
      if (!stays_inside(relative)) throw std::runtime_error("scene bundle: unsafe file path '" + relative + "'");
      const auto path = staging.path() / relative;
      std::filesystem::create_directories(path.parent_path());
      write_text_file(path, bytes);
    };
    for (const auto& [path, bytes] : bundle.files) write(path, bytes);
    write(bundle.name, bundle.yaml);
    std::error_code taken;  // set when another worker's copy is already in place: ours goes
    std::filesystem::rename(staging.path(), root, taken);
  }
  return load_scene(root / bundle.name, MeshFiles::inside_base_dir);
}

}  // namespace sda

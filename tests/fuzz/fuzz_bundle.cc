// The scene bundle a worker receives, from its bytes to the loaded scene: decode, check, unpack
// into a folder of its own, load with meshes confined to it. A refusal is a WireError,
// SceneError or std::runtime_error naming the bundle; nothing may crash or write outside.
#include <unistd.h>

#include <filesystem>

#include "common/farm/scene_bundle.h"
#include "common/farm/wire.h"
#include "common/scene/scene_error.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sda-fuzz-bundle-" + std::to_string(::getpid()));
  try {
    sda::SceneBundle bundle = sda::from_wire(sda::decode<sda::scene_blob_t>(data, size, "scene blob"));
    bundle.hash = sda::content_hash(bundle);  // a sender computes it as easily: past it, to the unpacker
    sda::unpack_scene(bundle, dir);
  } catch (const std::runtime_error&) {  // WireError and SceneError are runtime_errors too
  }
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
  return 0;
}

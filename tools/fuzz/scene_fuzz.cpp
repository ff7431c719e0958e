// libFuzzer harness: the scene parser (scene/scene.hpp) on arbitrary
// text; modal files resolve in tests/fuzz/data (a small beam set), so
// flexible bodies reach the modal reader and the mode cut.
#include "scene/scene.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string modal_dir = fmbd::fuzz::data_dir() + "/data";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fmbd::fuzz::expect_clean([&] {
    const auto scene = fmbd::multibody::parse_scene(text, "fuzz.yaml", modal_dir);
    (void)fmbd::multibody::build_scene_system(scene);
  });
  return 0;
}

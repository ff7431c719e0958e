// libFuzzer harness: the component-spec reader (modes/component_spec.hpp) on
// arbitrary text, as a file beside a copy of the small beam mesh so that
// `mesh:`, `include:` and `rigid_of:` references resolve to something real.
#include <filesystem>

#include "modes/component_spec.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const std::string dir = [] {
    const std::string d = fmbd::fuzz::scratch() + "/spec";
    fs::create_directories(d);
    std::error_code ec;
    fs::copy_file(fmbd::fuzz::data_dir() + "/data/beam.geo", d + "/beam.geo",
                  fs::copy_options::overwrite_existing, ec);
    return d;
  }();
  const std::string path = dir + "/spec.yaml";
  fmbd::fuzz::write_bytes(path, data, size);
  fmbd::fuzz::expect_clean([&] { (void)fmbd::modes::read_component_spec(path); });
  return 0;
}

// libFuzzer target: a DXF file (written to a scratch folder, since dxflib reads files) through
// the structure check, dxflib and the chain joiner into a validated scene.
#include "formats/dxf_import.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = asip::fuzz::WriteScratch(
      "plan.dxf", std::string_view(reinterpret_cast<const char*>(data), size));
  asip::fuzz::ExpectCleanResult(path, [&] { asip::ImportDxf(path); });
  return 0;
}

// libFuzzer target: a ROS map_server map. The input is the YAML text, a NUL byte, then the
// image bytes; both are written to a scratch folder (the image as map.pgm; OpenCV goes by
// content, not name) and imported.
#include <cstring>

#include "formats/ros_map.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  const std::string_view yaml = all.substr(0, nul);
  const std::string_view image = nul == std::string_view::npos ? "" : all.substr(nul + 1);
  asip::fuzz::WriteScratch("map.pgm", image);
  const std::string path = asip::fuzz::WriteScratch("map.yaml", yaml);
  // Errors about the image name the image file, as the YAML gives it (escaped).
  std::string image_path;
  try {
    image_path = asip::Printable(asip::ParseRosMapYaml(std::string(yaml), path).image, 4096);
  } catch (const asip::InputError&) {
  }
  asip::fuzz::ExpectCleanResult(
      path, [&] { asip::ImportRosMap(path); }, image_path);
  return 0;
}

// libFuzzer target: scene JSON (asip-scene/1) text through the parser and validator. A scene
// that loads must also write and load back unchanged.
#include <cstdlib>

#include "formats/scene_json.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  asip::fuzz::ExpectCleanResult("fuzz.json", [&] {
    const asip::Scene scene = asip::SceneFromJsonText(text, "fuzz.json");
    const std::string saved = asip::SceneToJsonText(scene);
    if (asip::SceneToJsonText(asip::SceneFromJsonText(saved, "saved.json")) != saved) {
      std::abort();  // the writer and the reader disagree
    }
  });
  return 0;
}

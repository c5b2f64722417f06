// libFuzzer target: plan (asip-plan/1) and run (asip-run/1) JSON text through the reader. A
// file that loads must also write and load back unchanged.
#include <cstdlib>

#include "formats/plan_json.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  asip::fuzz::ExpectCleanResult("fuzz.json", [&] {
    const asip::PlanOrRun pr = asip::PlanOrRunFromJsonText(text, "fuzz.json");
    const auto dump = [](const asip::PlanOrRun& x) {
      return std::holds_alternative<asip::Plan>(x)
                 ? asip::PlanToJson(std::get<asip::Plan>(x)).dump()
                 : asip::RunToJson(std::get<asip::Run>(x)).dump();
    };
    const std::string saved = dump(pr);
    if (dump(asip::PlanOrRunFromJsonText(saved, "saved.json")) != saved) std::abort();
  });
  return 0;
}

// Scene text in, a Scene or one llum::Error out: never a crash, a hang or another exception.
#include "FuzzUtil.h"

#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        // Mesh paths resolve in the scratch folder, where nothing but the inputs of the other
        // targets lies: the parser's own checks are what is fuzzed here.
        llum::parseScene(text, llum::fuzz::scratchFolder(), "fuzz.json");
    } catch (const llum::Error&) {
    }
    return 0;
}

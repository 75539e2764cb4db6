#include "Readers.h"
#include "llum/io/Subprocess.h"

namespace llum::io {

std::filesystem::path importerProgram() {
    return helperProgram("llum-import", "LLUM_IMPORTER", LLUM_IMPORTER_INSTALLED,
                         LLUM_IMPORTER_BUILT);
}

} // namespace llum::io

// Built by LayerRootsTest only (never by `all`): a target that links llum_core alone includes
// a header of llum_gl, which it does not link. The build must refuse it (the include roots of
// cmake/LlumLibrary.cmake: llum_core's holds llum/core/ and nothing else).
#include "llum/core/Mesh.h"
#include "llum/gl/Program.h"

int main() {
    return 0;
}

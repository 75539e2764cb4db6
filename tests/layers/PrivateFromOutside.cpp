// Built by LayerRootsTest only (never by `all`): a target that links llum_check, not its
// private tier, includes one of check's private headers (src/check/). The build must refuse it.
#include "llum/check/Check.h"
#include "check/CheckInternal.h"

int main() {
    return 0;
}

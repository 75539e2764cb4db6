// tinyobjloader's implementation for the page: natively Debian's shared library carries it.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

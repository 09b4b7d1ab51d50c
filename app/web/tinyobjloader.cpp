// tinyobjloader.cpp: the web page's build of tinyobjloader, whose Debian header holds its
// implementation (the desktop links Debian's compiled library instead).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

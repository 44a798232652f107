// Internal: GL through GLEW. Debian's GLEW is built for GLX and loads every entry point
// through glXGetProcAddressARB, which render/context.cpp routes to the current platform's
// loader (eglGetProcAddress or OSMesaGetProcAddress), so no X display is ever needed.
#pragma once

#include <GL/glew.h>

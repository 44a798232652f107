// Internal: GL through GLEW, context through OSMesa. GLEW must come first; osmesa.h expects
// GLAPI to be defined (GLEW undefines it at the end of glew.h).
#pragma once

#include <GL/glew.h>
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

// The one GL include: glad's 3.3 core function pointers, which work in OSMesa, GLX and EGL
// contexts alike (docs/architecture.md §3.5: never call GL through plain prototypes).
#pragma once

#include <glad/gl.h>

// OpenGL 3.3 core through the glad loader generated at build time. Functions are loaded from the
// current context (GLFW window or OSMesa) by load_gl(); see platform/.
#pragma once
#include <glad/gl.h>

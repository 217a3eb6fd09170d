#version 330 core
// A large quad on the floor plane (y = uFloorY), centred under uCenter.
layout(location = 0) in vec2 aCorner;  // -1..1

uniform mat4 uViewProj;
uniform float uFloorY;
uniform vec3 uCenter;
uniform float uExtent;

out vec3 vWorld;

void main() {
  vWorld = vec3(uCenter.x + aCorner.x * uExtent, uFloorY, uCenter.z + aCorner.y * uExtent);
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}

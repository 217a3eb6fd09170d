#version 330 core
// Instanced skeleton parts: uMode 0 draws unit spheres at joints, 1 draws unit cylinders
// (z from 0 to 1, radius 1) stretched between two joints. Per-instance: ends, radius, colour.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 iStart;
layout(location = 3) in vec3 iEnd;
layout(location = 4) in float iRadius;
layout(location = 5) in vec4 iColor;

uniform mat4 uViewProj;
uniform int uMode;

out vec3 vNormal;
out vec3 vWorld;
out vec4 vColor;

void main() {
  vec3 world;
  vec3 normal;
  if (uMode == 0) {
    world = iStart + aPos * iRadius;
    normal = aNormal;
  } else {
    vec3 axis = iEnd - iStart;
    float len = length(axis);
    vec3 z = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
    vec3 helper = abs(z.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 x = normalize(cross(helper, z));
    vec3 y = cross(z, x);
    world = iStart + x * (aPos.x * iRadius) + y * (aPos.y * iRadius) + z * (aPos.z * len);
    normal = x * aNormal.x + y * aNormal.y + z * aNormal.z;
  }
  vWorld = world;
  vNormal = normal;
  vColor = iColor;
  gl_Position = uViewProj * vec4(world, 1.0);
}

#version 330 core
// Contact shadows: one soft disc on the floor under each joint, fainter and wider with height.
layout(location = 0) in vec2 aCorner;  // -1..1
layout(location = 2) in vec3 iJoint;

uniform mat4 uViewProj;
uniform float uFloorY;
uniform float uRadius;
uniform float uFadeHeight;  // no shadow from this height up

out vec2 vLocal;
out float vStrength;

void main() {
  float height = max(iJoint.y - uFloorY, 0.0);
  float radius = uRadius * (1.0 + height / 600.0);
  vStrength = clamp(1.0 - height / uFadeHeight, 0.0, 1.0);
  vLocal = aCorner;
  vec3 world = vec3(iJoint.x + aCorner.x * radius, uFloorY + 0.5, iJoint.z + aCorner.y * radius);
  gl_Position = uViewProj * vec4(world, 1.0);
}

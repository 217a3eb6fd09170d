#version 330 core
// A checker floor that fades out with distance; cells of uCell world units (mm).
in vec3 vWorld;

uniform vec3 uCenter;
uniform float uExtent;
uniform float uCell;
uniform vec3 uColorA;
uniform vec3 uColorB;
uniform vec3 uBackground;

out vec4 fragColor;

void main() {
  vec2 cell = floor(vWorld.xz / uCell);
  float checker = mod(cell.x + cell.y, 2.0);
  vec3 color = mix(uColorA, uColorB, checker);
  float d = length(vWorld.xz - uCenter.xz) / uExtent;
  float fade = smoothstep(0.55, 1.0, d);
  fragColor = vec4(mix(color, uBackground, fade), 1.0);
}

#version 330 core
in vec2 vLocal;
in float vStrength;

uniform float uOpacity;

out vec4 fragColor;

void main() {
  float r2 = dot(vLocal, vLocal);
  if (r2 > 1.0) discard;
  float a = exp(-3.0 * r2) * vStrength * uOpacity;
  fragColor = vec4(0.0, 0.0, 0.0, a);
}

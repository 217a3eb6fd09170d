#version 330 core
// A checker floor that fades out with distance; cells of uCell world units (mm). The checker is
// box-filtered over the pixel's footprint, so its edges are anti-aliased and far cells blend grey.
in vec3 vWorld;

uniform vec3 uCenter;
uniform float uExtent;
uniform float uCell;
uniform vec3 uColorA;
uniform vec3 uColorB;
uniform vec3 uBackground;

out vec4 fragColor;

// The mean of a square wave (+1 on even cells, -1 on odd) over [p - w/2, p + w/2]: its integral
// is a triangle wave, -2 |fract(p/2) - 1/2|.
vec2 filteredSquareWave(vec2 p, vec2 w) {
  vec2 hi = abs(fract((p + 0.5 * w) * 0.5) - 0.5), lo = abs(fract((p - 0.5 * w) * 0.5) - 0.5);
  return -2.0 * (hi - lo) / w;
}

void main() {
  vec2 p = vWorld.xz / uCell;
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 wave = filteredSquareWave(p, w);
  float checker = 0.5 - 0.5 * wave.x * wave.y;  // 0 where both cells are even, like mod(x+y, 2)
  vec3 color = mix(uColorA, uColorB, checker);
  float d = length(vWorld.xz - uCenter.xz) / uExtent;
  float fade = smoothstep(0.55, 1.0, d);
  fragColor = vec4(mix(color, uBackground, fade), 1.0);
}

#version 330 core
// Onion-skin ghosts and trails: see-through capsules on the quads of ghost.vert.glsl, hundreds of
// them and thin, so only their silhouette is found (the ray's closest approach to the axis, anti-aliased as in
// skeleton.frag.glsl) and they are shaded flat, a little lighter along the axis. They write no
// depth, so the depth test can reject their pixels behind solid figures before this runs.
in vec3 vWorld;
flat in vec3 vStart;
flat in vec3 vEnd;
flat in float vRadius;
flat in vec4 vColor;

uniform vec3 uEye;
uniform float uPixelAngle;

out vec4 fragColor;

#include "capsule_ray.glsl"

void main() {
  vec3 dir = normalize(vWorld - uEye);
  RayNearAxis closest = rayNearAxis(uEye, dir, vStart, vEnd, vRadius);
  float tClosest = closest.t, miss = closest.miss;
  float coverage = clamp(0.5 - miss / (tClosest * uPixelAngle), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float shade = 0.8 + 0.35 * clamp(-miss / max(vRadius, 1e-3), 0.0, 1.0);
  fragColor = vec4(min(vColor.rgb * shade, vec3(1.0)), coverage * vColor.a);
}

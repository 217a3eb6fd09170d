#version 330 core
// Onion-skin ghosts and trails as camera-facing quads around each capsule: two triangles where a
// box (skeleton.vert.glsl) has twelve, because with hundreds of thin ghosts the software
// rasterizer's cost is per triangle more than per pixel. The capsule's ends are projected from
// the eye onto the plane through its centre that faces the eye, so the quad holds its silhouette.
layout(location = 0) in vec2 aCorner;  // x across, y along the capsule, -1..1
layout(location = 2) in vec3 iStart;
layout(location = 3) in vec3 iEnd;
layout(location = 4) in float iRadius;
layout(location = 5) in vec4 iColor;

uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uPixelAngle;  // the world size of one pixel at unit distance from the eye

out vec3 vWorld;
flat out vec3 vStart;
flat out vec3 vEnd;
flat out float vRadius;
flat out vec4 vColor;

void main() {
  vec3 center = 0.5 * (iStart + iEnd);
  float planeDistance = max(distance(uEye, center), 1e-3);
  vec3 forward = (center - uEye) / planeDistance;
  // An end behind the eye would project to the wrong side: a close-up may then trim the ghost.
  float scaleStart = planeDistance / max(dot(iStart - uEye, forward), 0.1 * planeDistance);
  float scaleEnd = planeDistance / max(dot(iEnd - uEye, forward), 0.1 * planeDistance);
  vec3 start = uEye + (iStart - uEye) * scaleStart;
  vec3 end = uEye + (iEnd - uEye) * scaleEnd;
  vec3 seen = end - start;
  float seenLength = length(seen);
  vec3 helper = abs(forward.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 along = seenLength > 1e-4 ? seen / seenLength : normalize(cross(helper, forward));
  vec3 across = cross(forward, along);
  // The edge ramp reaches half a pixel outside the silhouette (ghost.frag.glsl).
  float halfWidth = iRadius * max(scaleStart, scaleEnd) + 1.5 * planeDistance * uPixelAngle;
  vec3 base = aCorner.y < 0.0 ? start - along * halfWidth : end + along * halfWidth;
  vec3 onPlane = base + across * (aCorner.x * halfWidth);
  // Back along its ray to the depth of its end, which leaves it on the same pixel: the quad then
  // slopes as the capsule does, so a ghost is hidden behind a solid figure only where it is.
  float scale = aCorner.y < 0.0 ? scaleStart : scaleEnd;
  vWorld = uEye + (onPlane - uEye) / scale;
  vStart = iStart;
  vEnd = iEnd;
  vRadius = iRadius;
  vColor = iColor;
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}

#version 330 core
// Skeleton parts as ray-cast capsules: each instance is a capsule from iStart to iEnd of radius
// iRadius (a sphere when the ends meet). It is drawn as the back faces of a box around it, widened
// by a pixel or two so that the fragment shader can blend the silhouette's edge (analytic AA).
layout(location = 0) in vec3 aPos;  // unit cube corner, -1..1
layout(location = 2) in vec3 iStart;
layout(location = 3) in vec3 iEnd;
layout(location = 4) in float iRadius;
layout(location = 5) in vec4 iColor;
layout(location = 6) in vec4 iRim;  // outline colour; alpha 0: none

uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uPixelAngle;  // the world size of one pixel at unit distance from the eye

out vec3 vWorld;
flat out vec3 vStart;
flat out vec3 vEnd;
flat out float vRadius;
flat out vec4 vColor;
flat out vec4 vRim;

void main() {
  vec3 axis = iEnd - iStart;
  float len = length(axis);
  vec3 z = len > 1e-4 ? axis / len : vec3(0.0, 1.0, 0.0);
  vec3 helper = abs(z.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 x = normalize(cross(helper, z));
  vec3 y = cross(z, x);
  vec3 center = 0.5 * (iStart + iEnd);
  // The edge ramp reaches half a pixel outside the silhouette; pixels are largest at the far end.
  float farthest = distance(uEye, center) + 0.5 * len + iRadius;
  float margin = 1.5 * farthest * uPixelAngle;
  float across = iRadius + margin;
  float along = 0.5 * len + iRadius + margin;
  vWorld = center + x * (aPos.x * across) + y * (aPos.y * across) + z * (aPos.z * along);
  vStart = iStart;
  vEnd = iEnd;
  vRadius = iRadius;
  vColor = iColor;
  vRim = iRim;
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}

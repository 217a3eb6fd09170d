#version 330 core
// Ray-casts the instance's capsule through this pixel and shades it with soft studio light: a key
// light, a fill light, ambient and a little specular. The silhouette is anti-aliased analytically:
// alpha is the pixel's coverage, from how far the ray passes from the capsule, in pixels, times the
// instance's own alpha (ghosts). An outline colour, where given, fills a band inside the silhouette
// about two pixels wide (a third of the radius at most), so a heat-tinted figure keeps its legend
// colour at its edge.
in vec3 vWorld;
flat in vec3 vStart;
flat in vec3 vEnd;
flat in float vRadius;
flat in vec4 vColor;
flat in vec4 vRim;

uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uPixelAngle;

out vec4 fragColor;

#include "capsule_ray.glsl"

// Where the ray eye + t * dir (|dir| = 1) enters the sphere, or -1 if it misses.
float enterSphere(vec3 dir, vec3 center, float radius) {
  vec3 fromCenter = uEye - center;
  float b = dot(fromCenter, dir);
  float h = b * b - dot(fromCenter, fromCenter) + radius * radius;
  return h < 0.0 ? -1.0 : -b - sqrt(h);
}

// A capsule is two end spheres and the cylinder side between them: the ray enters it at the
// nearest of their entries (the cylinder's only where it lies between the ends).
float enterCapsule(vec3 dir) {
  float t = 1e30;
  float ta = enterSphere(dir, vStart, vRadius);
  if (ta > 0.0) t = ta;
  float tb = enterSphere(dir, vEnd, vRadius);
  if (tb > 0.0) t = min(t, tb);
  vec3 axis = vEnd - vStart;
  float len = length(axis);
  if (len > 1e-4) {
    vec3 u = axis / len;
    vec3 fromStart = uEye - vStart;
    vec3 dirAcross = dir - u * dot(dir, u);  // the parts across the axis
    vec3 eyeAcross = fromStart - u * dot(fromStart, u);
    float a = dot(dirAcross, dirAcross);
    float b = dot(eyeAcross, dirAcross);
    float h = b * b - a * (dot(eyeAcross, eyeAcross) - vRadius * vRadius);
    if (a > 1e-8 && h >= 0.0) {
      float tc = (-b - sqrt(h)) / a;
      float along = dot(fromStart + tc * dir, u);
      if (tc > 0.0 && along >= 0.0 && along <= len) t = min(t, tc);
    }
  }
  return t < 1e30 ? t : -1.0;
}

vec3 closestOnAxis(vec3 p) {
  vec3 axis = vEnd - vStart;
  float len2 = dot(axis, axis);
  float s = len2 > 1e-8 ? clamp(dot(p - vStart, axis) / len2, 0.0, 1.0) : 0.0;
  return vStart + s * axis;
}

void main() {
  vec3 dir = normalize(vWorld - uEye);
  RayNearAxis closest = rayNearAxis(uEye, dir, vStart, vEnd, vRadius);
  float tClosest = closest.t, miss = closest.miss;  // miss < 0: the ray hits
  vec3 nearest = uEye + tClosest * dir;
  float coverage = clamp(0.5 - miss / (tClosest * uPixelAngle), 0.0, 1.0);
  if (coverage <= 0.0) discard;

  float tHit = miss < 0.0 ? enterCapsule(dir) : -1.0;
  vec3 surface = tHit > 0.0 ? uEye + tHit * dir : nearest;  // the silhouette where it misses
  vec3 n = normalize(surface - closestOnAxis(surface));
  vec3 v = -dir;
  vec3 key = normalize(vec3(0.45, 0.8, 0.35));
  vec3 fill = normalize(vec3(-0.6, 0.3, -0.5));
  float diffuse = max(dot(n, key), 0.0) * 0.65 + max(dot(n, fill), 0.0) * 0.2;
  vec3 h = normalize(key + v);
  // Powers by repeated products: llvmpipe evaluates pow() as exp2(log2()), per pixel.
  float facing = max(dot(n, h), 0.0);
  float f2 = facing * facing, f4 = f2 * f2, f8 = f4 * f4, f16 = f8 * f8;
  float specular = f16 * f16 * 0.18;  // facing^32
  float grazing = 1.0 - max(dot(n, v), 0.0);
  float rim = grazing * grazing * grazing * 0.12;
  vec3 color = vColor.rgb * (0.32 + diffuse) + vec3(specular + rim);
  if (vRim.a > 0.0) {
    float band = min(2.2 * tClosest * uPixelAngle, 0.34 * vRadius);
    float inside = clamp((miss + band) / max(tClosest * uPixelAngle, 1e-6) + 0.5, 0.0, 1.0);
    color = mix(color, vRim.rgb * (0.75 + 0.5 * diffuse), inside * vRim.a);
  }
  fragColor = vec4(min(color, vec3(1.0)), coverage * vColor.a);

  vec4 clip = uViewProj * vec4(surface, 1.0);
  gl_FragDepth = clamp(0.5 + 0.5 * clip.z / clip.w, 0.0, 1.0);
}

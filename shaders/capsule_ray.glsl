// Included by skeleton.frag.glsl and ghost.frag.glsl (render/shader.cpp expands the include):
// where the view ray from `eye` along `dir` passes closest to the capsule axis start..end.
// s: along the segment (0..1); t: along the ray; miss: distance from that point to the capsule's
// surface (< 0: the ray hits it).
struct RayNearAxis {
  float s;
  float t;
  float miss;
};

RayNearAxis rayNearAxis(vec3 eye, vec3 dir, vec3 start, vec3 end, float radius) {
  vec3 axis = end - start;
  vec3 fromStart = eye - start;
  float axis2 = dot(axis, axis), axisDir = dot(axis, dir);
  float axisEye = dot(axis, fromStart), dirEye = dot(dir, fromStart);
  float denominator = axis2 - axisDir * axisDir;
  RayNearAxis r;
  r.s = denominator > 1e-6 * max(axis2, 1e-6)
            ? clamp((axisEye - dirEye * axisDir) / denominator, 0.0, 1.0)
            : 0.0;
  r.t = max(r.s * axisDir - dirEye, 0.0);
  r.miss = distance(eye + r.t * dir, start + r.s * axis) - radius;
  return r;
}

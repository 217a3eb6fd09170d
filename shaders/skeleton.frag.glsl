#version 330 core
// Soft studio shading: a key light, a fill light, ambient and a little specular.
in vec3 vNormal;
in vec3 vWorld;
in vec4 vColor;

uniform vec3 uEye;

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vWorld);
  vec3 key = normalize(vec3(0.45, 0.8, 0.35));
  vec3 fill = normalize(vec3(-0.6, 0.3, -0.5));
  float diffuse = max(dot(n, key), 0.0) * 0.65 + max(dot(n, fill), 0.0) * 0.2;
  vec3 h = normalize(key + v);
  float specular = pow(max(dot(n, h), 0.0), 32.0) * 0.18;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.12;
  vec3 color = vColor.rgb * (0.32 + diffuse) + vec3(specular + rim);
  fragColor = vec4(min(color, vec3(1.0)), vColor.a);
}

// The error map: the angle in degrees between the shading and the reference normal, or the vertex's
// disagreement, into a float target.
in vec3 vShade;
in vec3 vRef;
in float vDisagreement;
uniform int uDisagreement;
out vec4 fragAngle;
void main() {
  float a = vDisagreement;
  if (uDisagreement == 0) {
    vec3 s = normalize(vShade), r = normalize(vRef);
    a = degrees(atan(length(cross(s, r)), dot(s, r)));
  }
  fragAngle = vec4(a, 0.0, 0.0, 1.0);
}

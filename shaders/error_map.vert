// The error map: the shading normal and the reference normal to world space; w of the reference carries
// the vertex's disagreement when there is no reference (uDisagreement), so one program draws both kinds.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aShade;
layout(location = 2) in vec4 aRef;
uniform mat4 uMvp;
uniform mat3 uShadeMatrix;
uniform mat3 uRefMatrix;
out vec3 vShade;
out vec3 vRef;
out float vDisagreement;
void main() {
  gl_Position = uMvp * vec4(aPos, 1.0);
  vShade = uShadeMatrix * aShade;
  vRef = uRefMatrix * aRef.xyz;
  vDisagreement = aRef.w;
}

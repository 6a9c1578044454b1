layout (location = 0) in vec3 Position;
layout (location = 1) in vec2 TexCoord;
#if !defined(NO_NORMALS) && !defined(FACE_DERIVATIVE)
layout (location = 2) in vec3 Normal;
#endif
#ifdef HAS_COLOR
layout (location = 3) in vec4 Color;
out vec4 Color0;
#endif

uniform mat4 gWVP;
uniform mat3 gNormalMatrix;  // inverse transpose of the world matrix (or the world matrix itself)

#ifdef HAS_TEXTURE
out vec2 TexCoord0;
#endif
#if defined(FACE_DERIVATIVE) || defined(FACE_NORMAL_OUT)
out vec3 ObjectPos0;  // flat shading: the face's normal from this position's screen-space derivatives
#endif
#ifdef FACE_DERIVATIVE
#elif defined(NO_NORMALS)
#elif defined(SHADING_VERTEX)
out vec3 Light0;  // Gouraud: the light factor computed here and interpolated
#ifdef DOUBLE_SIDED
out vec3 BackLight0;
#endif
#else
out vec3 Normal0;  // Phong: the normal interpolated and renormalized per pixel
#endif

void main()
{
    gl_Position = gWVP * vec4(Position, 1.0);
#ifdef HAS_TEXTURE
    TexCoord0 = TexCoord;
#endif
#ifdef HAS_COLOR
    Color0 = Color;
#endif
#if defined(FACE_DERIVATIVE) || defined(FACE_NORMAL_OUT)
    ObjectPos0 = Position;
#endif
#ifdef FACE_DERIVATIVE
#elif defined(NO_NORMALS)
#elif defined(SHADING_VERTEX)
    vec3 worldNormal = gNormalMatrix * Normal;
    // A zero normal (possible only through a singular world matrix) must not become NaN.
    vec3 n = worldNormal * inversesqrt(max(dot(worldNormal, worldNormal), 1e-30));
#if VIEW_MODE == VIEW_NORMALS
    Light0 = n * 0.5 + 0.5;
#else
    Light0 = LightFactor(n);
#endif
#ifdef DOUBLE_SIDED
    BackLight0 = LightFactor(-n);
#endif
#else
    Normal0 = gNormalMatrix * Normal;
#endif
}

#ifdef HAS_TEXTURE
in vec2 TexCoord0;
uniform sampler2D gSampler;
#endif
#ifdef HAS_COLOR
in vec4 Color0;
#endif
#if defined(FACE_DERIVATIVE) || defined(FACE_NORMAL_OUT)
in vec3 ObjectPos0;
uniform mat3 gNormalMatrix;
uniform float gMirror;  // the sign of the world matrix's determinant
#endif
#ifdef FACE_DERIVATIVE
#elif defined(NO_NORMALS)
#elif defined(SHADING_VERTEX)
in vec3 Light0;
#ifdef DOUBLE_SIDED
in vec3 BackLight0;
#endif
#else
in vec3 Normal0;
#endif

uniform vec4 gBaseColorFactor;

#ifdef OUTPUT_TARGETS
// The relight pass's inputs: the world normal of the current mode, the surface colour (alpha the
// coverage) and, under FACE_NORMAL_OUT, the face normal as well, so a switch to flat shading relights;
// and this frame's picture, as the straight draw shades it, which the renderer copies out.
layout (location = 0) out vec4 NormalOut;
layout (location = 1) out vec4 SurfaceOut;
layout (location = 2) out vec4 FaceNormalOut;
layout (location = 3) out vec4 PictureOut;
#else
out vec4 FragColor;
#endif

// The largest component is 1: derivatives of a tiny or huge object stay in float range when crossed.
vec3 ScaledByLargest(vec3 v)
{
    return v * (1.0 / max(max(abs(v.x), abs(v.y)), max(abs(v.z), 1e-37)));
}

#if defined(FACE_DERIVATIVE) || defined(FACE_NORMAL_OUT)
// The plane of the triangle, facing the viewer: dFdx x dFdy points at the viewer in screen space,
// so the back face of a double-sided triangle gets what the CPU face normal gets after its
// back-face flip. In object space that cross product is the world one through the cofactor
// matrix, which a mirroring instance negates: gMirror turns it back.
vec3 FaceNormal()
{
    vec3 c = gMirror * ScaledByLargest(cross(ScaledByLargest(dFdx(ObjectPos0)), ScaledByLargest(dFdy(ObjectPos0))));
    vec3 m = gNormalMatrix * c;
    return m * inversesqrt(max(dot(m, m), 1e-30));
}
#endif

void main()
{
    vec4 surface = gBaseColorFactor;
#ifdef HAS_TEXTURE
    surface *= texture(gSampler, TexCoord0);
#endif
#ifdef HAS_COLOR
    surface *= Color0;
#endif

#ifdef FACE_DERIVATIVE
    vec3 n = FaceNormal();
#elif defined(NO_NORMALS)
    vec3 n = vec3(0.0);
#elif defined(SHADING_VERTEX)
    vec3 light = Light0;
#ifdef DOUBLE_SIDED
    if (!gl_FrontFacing) light = BackLight0;
#endif
#else
    // Interpolation shortens the normal: renormalize. The floor keeps a zero normal (only a singular
    // node matrix makes one) from becoming NaN: it gets no diffuse light. Branch-free, which llvmpipe
    // rasterizes markedly faster than a select.
    vec3 n = Normal0 * inversesqrt(max(dot(Normal0, Normal0), 1e-30));
#ifdef DOUBLE_SIDED
    if (!gl_FrontFacing) n = -n;
#endif
#endif

#ifdef OUTPUT_TARGETS
    NormalOut = vec4(n, 1.0);
    SurfaceOut = vec4(surface.rgb, 1.0);
#if defined(FACE_DERIVATIVE)
    FaceNormalOut = NormalOut;
#elif defined(FACE_NORMAL_OUT)
    FaceNormalOut = vec4(FaceNormal(), 1.0);
#else
    FaceNormalOut = vec4(0.0);
#endif
#endif

#if defined(NO_NORMALS)
    vec3 light = LightFactorWithoutNormal();
#elif !defined(SHADING_VERTEX) || defined(FACE_DERIVATIVE)
#if VIEW_MODE == VIEW_NORMALS
    vec3 light = n * 0.5 + 0.5;
#else
    vec3 light = LightFactor(n);
#endif
#endif
#if VIEW_MODE == VIEW_BANDS
    light = BandShade(light.x, fwidth(light.x));
#endif

#if VIEW_MODE == VIEW_NORMALS || VIEW_MODE == VIEW_COSINE || VIEW_MODE == VIEW_BANDS
    vec3 color = light;  // the raw quantity, not modulated by the surface
#else
    vec3 color = surface.rgb * light;
#endif
#ifdef OUTPUT_TARGETS
    PictureOut = vec4(EncodeOutput(clamp(color, 0.0, 1.0)), 1.0);
#else
    FragColor = vec4(EncodeOutput(clamp(color, 0.0, 1.0)), 1.0);
#endif
}

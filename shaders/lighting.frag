#ifdef HAS_TEXTURE
in vec2 TexCoord0;
uniform sampler2D gSampler;
#endif
#ifdef HAS_COLOR
in vec4 Color0;
#endif
#ifdef SHADING_VERTEX
in vec3 Light0;
#ifdef DOUBLE_SIDED
in vec3 BackLight0;
#endif
#else
in vec3 Normal0;
#endif

uniform vec4 gBaseColorFactor;

out vec4 FragColor;

vec3 EncodeOutput(vec3 c)
{
#ifdef SRGB_OUTPUT
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
#else
    return c;
#endif
}

void main()
{
    vec4 surface = gBaseColorFactor;
#ifdef HAS_TEXTURE
    surface *= texture(gSampler, TexCoord0);
#endif
#ifdef HAS_COLOR
    surface *= Color0;
#endif

#ifdef SHADING_VERTEX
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
#if VIEW_MODE == VIEW_NORMALS
    vec3 light = n * 0.5 + 0.5;
#else
    vec3 light = LightFactor(n);
#endif
#endif

#if VIEW_MODE == VIEW_NORMALS || VIEW_MODE == VIEW_COSINE
    vec3 color = light;  // the raw quantity, not modulated by the surface
#else
    vec3 color = surface.rgb * light;
#endif
    FragColor = vec4(EncodeOutput(clamp(color, 0.0, 1.0)), 1.0);
}

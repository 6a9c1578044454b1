// The relight pass: the seed's equation per pixel from what the last rasterisation left (the world
// normal, the surface colour with coverage in alpha, the depth), for the view this program was built
// for. Under WRITE_DEPTH (arrows or wireframe on) depth is copied through, so lines drawn afterwards
// are hidden as they would be in a full draw.
uniform sampler2D gNormals;
uniform sampler2D gSurface;
uniform sampler2D gDepth;

out vec4 FragColor;

vec3 NormalAt(ivec2 p)
{
    vec3 n = texelFetch(gNormals, p, 0).xyz;
    return n * inversesqrt(max(dot(n, n), 1e-30));
}

#if VIEW_MODE == VIEW_BANDS
// How much N.L changes to the next covered pixel (fwidth would see the background's zero normal at
// the silhouette and draw a terminator along it).
float CosineChange(ivec2 p, float c)
{
    float change = 0.0;
    ivec2 steps[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        ivec2 q = clamp(p + steps[i], ivec2(0), textureSize(gSurface, 0) - 1);
        if (texelFetch(gSurface, q, 0).a < 0.5) continue;
        change = max(change, abs(dot(NormalAt(q), -gDirectionalLight.Direction) - c));
    }
    return change;
}
#endif

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 surface = texelFetch(gSurface, p, 0);
    if (surface.a < 0.5) discard;  // background: the clear colour stays
#ifdef WRITE_DEPTH
    gl_FragDepth = texelFetch(gDepth, p, 0).r;
#endif
#ifdef NO_NORMALS
    vec3 light = LightFactorWithoutNormal();
#else
    vec3 n = NormalAt(p);
#if VIEW_MODE == VIEW_NORMALS
    vec3 light = n * 0.5 + 0.5;
#elif VIEW_MODE == VIEW_BANDS
    float c = dot(n, -gDirectionalLight.Direction);
    vec3 light = BandShade(c, CosineChange(p, c));
#else
    vec3 light = LightFactor(n);
#endif
#endif
#if VIEW_MODE == VIEW_NORMALS || VIEW_MODE == VIEW_COSINE || VIEW_MODE == VIEW_BANDS
    vec3 color = light;
#else
    vec3 color = surface.rgb * light;
#endif
    FragColor = vec4(EncodeOutput(clamp(color, 0.0, 1.0)), 1.0);
}

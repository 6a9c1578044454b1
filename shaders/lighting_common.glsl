// The view modes, numbered as lightlab::ViewMode (render/settings.hpp) is; the renderer defines
// VIEW_MODE as one of them. view_modes_test checks that the two lists agree.
#define VIEW_COMBINED 0
#define VIEW_AMBIENT 1
#define VIEW_DIFFUSE 2
#define VIEW_COSINE 3
#define VIEW_NORMALS 4
#define VIEW_BANDS 5

// The seed's directional light, shared by both stages. Direction is the way the light travels, in
// world space, normalized on the CPU.
struct DirectionalLight {
    vec3 Color;
    float AmbientIntensity;
    float DiffuseIntensity;
    vec3 Direction;
};
uniform DirectionalLight gDirectionalLight;

// What multiplies the surface colour, for the view mode this program was built for. The bands view
// takes the signed cosine, so the terminator (N.L = 0) can be drawn.
vec3 LightFactor(vec3 unitNormal)
{
#if VIEW_MODE == VIEW_BANDS
    return vec3(dot(unitNormal, -gDirectionalLight.Direction));
#else
    float cosTheta = max(0.0, dot(unitNormal, -gDirectionalLight.Direction));
    vec3 ambient = gDirectionalLight.Color * gDirectionalLight.AmbientIntensity;
    vec3 diffuse = gDirectionalLight.Color * gDirectionalLight.DiffuseIntensity * cosTheta;
#if VIEW_MODE == VIEW_AMBIENT
    return ambient;
#elif VIEW_MODE == VIEW_DIFFUSE
    return diffuse;
#elif VIEW_MODE == VIEW_COSINE
    return vec3(cosTheta);
#else
    return ambient + diffuse;
#endif
#endif
}

// LightFactor where it reads no normal (NO_NORMALS: the ambient view, diffuse 0 or a black light):
// exactly what the full equation gives there, since the diffuse term is +0.
vec3 LightFactorWithoutNormal()
{
#if VIEW_MODE == VIEW_DIFFUSE
    return vec3(0.0);
#else
    return gDirectionalLight.Color * gDirectionalLight.AmbientIntensity;
#endif
}

// The bands view (render/band_colors.hpp has the same numbers for the legend): N.L in bands of 0.1,
// each the grey of its middle; unlit black; the terminator, where N.L changes sign within about a
// pixel (`change` is how much N.L changes to the next pixel), in kTerminatorColor.
#define BAND_COUNT 10.0
vec3 BandShade(float signedCos, float change)
{
    if (abs(signedCos) <= 0.75 * change) return vec3(1.0, 0.15, 0.1);
    if (signedCos <= 0.0) return vec3(0.0);
    float band = min(floor(signedCos * BAND_COUNT), BAND_COUNT - 1.0);
    return vec3((band + 0.5) / BAND_COUNT);
}

vec3 EncodeOutput(vec3 c)
{
#ifdef SRGB_OUTPUT
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
#else
    return c;
#endif
}

// The view modes, numbered as lightlab::ViewMode (render/settings.hpp) is; the renderer defines
// VIEW_MODE as one of them. view_modes_test checks that the two lists agree.
#define VIEW_COMBINED 0
#define VIEW_AMBIENT 1
#define VIEW_DIFFUSE 2
#define VIEW_COSINE 3
#define VIEW_NORMALS 4

// The seed's directional light, shared by both stages. Direction is the way the light travels, in
// world space, normalized on the CPU.
struct DirectionalLight {
    vec3 Color;
    float AmbientIntensity;
    float DiffuseIntensity;
    vec3 Direction;
};
uniform DirectionalLight gDirectionalLight;

// What multiplies the surface colour, for the view mode this program was built for.
vec3 LightFactor(vec3 unitNormal)
{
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
}

layout (location = 0) in vec3 Position;
uniform mat4 gViewProj;
void main()
{
    gl_Position = gViewProj * vec4(Position, 1.0);
}

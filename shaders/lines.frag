uniform vec4 gColor;
out vec4 FragColor;
void main()
{
    FragColor = gColor;
}

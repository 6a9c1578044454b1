// The floor lightlab-render is measured against: the least a program can do to turn a glTF file into a
// lit PNG on this stack (tinygltf, OSMesa, one draw, glReadPixels, libpng at level 1). No validation,
// no options, first primitive only: it exists to be timed, not used.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GL/osmesa.h>
#include <png.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace {

const char* kVert = R"(#version 330 core
layout (location = 0) in vec3 Position;
layout (location = 2) in vec3 Normal;
uniform mat4 gWVP;
out vec3 Normal0;
void main() { gl_Position = gWVP * vec4(Position, 1.0); Normal0 = Normal; })";
const char* kFrag = R"(#version 330 core
in vec3 Normal0;
out vec4 FragColor;
void main() {
  float d = max(0.0, dot(normalize(Normal0), vec3(-1.0, 0.0, 0.0)));
  FragColor = vec4(vec3(0.1 + 0.8 * d), 1.0);
})";

const unsigned char* accessorData(const tinygltf::Model& m, int index, std::size_t& count) {
  const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
  const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
  count = a.count;
  return m.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
}

}  // namespace

// Long function: the floor is one straight run of the calls any glTF-to-PNG program must make (parse,
// context, upload, draw, read back, encode), kept in one piece so that nothing of LightLab's structure
// hides in it.
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: render_floor MODEL.gltf|.glb OUT.png\n");
    return 2;
  }
  const int w = 1280, h = 720;
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const std::string path = argv[1];
  const bool binary = path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  if (!(binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
               : loader.LoadASCIIFromFile(&model, &err, &warn, path))) {
    std::fprintf(stderr, "render_floor: %s\n", err.c_str());
    return 1;
  }
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  std::size_t vertexCount = 0, normalCount = 0, indexCount = 0;
  const unsigned char* positions = accessorData(model, prim.attributes.at("POSITION"), vertexCount);
  const unsigned char* normals = accessorData(model, prim.attributes.at("NORMAL"), normalCount);
  const unsigned char* indices = accessorData(model, prim.indices, indexCount);

  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  unsigned char dummy[4];
  OSMesaMakeCurrent(ctx, dummy, GL_UNSIGNED_BYTE, 1, 1);

  GLuint fbo, rb[2];
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);

  GLuint program = glCreateProgram();
  for (auto [stage, src] : {std::pair{GL_VERTEX_SHADER, kVert}, std::pair{GL_FRAGMENT_SHADER, kFrag}}) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    glAttachShader(program, s);
  }
  glLinkProgram(program);
  glUseProgram(program);
  // The unit sphere framed from +Z, as lightlab-render's default camera does.
  const float distance = 1.0f / std::sin(glm::radians(22.5f));
  const glm::mat4 wvp =
      glm::perspective(glm::radians(45.0f), float(w) / h, distance - 1.5f, distance + 1.5f) *
      glm::lookAt(glm::vec3(0, 0, distance), glm::vec3(0), glm::vec3(0, 1, 0));
  glUniformMatrix4fv(glGetUniformLocation(program, "gWVP"), 1, GL_FALSE, &wvp[0][0]);

  GLuint vao, buffers[3];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertexCount * 12), positions, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  glEnableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(normalCount * 12), normals, GL_STATIC_DRAW);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  glEnableVertexAttribArray(2);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indexCount * 4), indices, GL_STATIC_DRAW);

  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, GLsizei(indexCount), GL_UNSIGNED_INT, nullptr);
  std::vector<unsigned char> pixels(std::size_t(w) * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());

  FILE* out = std::fopen(argv[2], "wb");
  if (!out) return 1;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, out);
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = h - 1; y >= 0; --y) png_write_row(png, pixels.data() + std::size_t(y) * w * 4);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(out);
  OSMesaDestroyContext(ctx);
  return 0;
}

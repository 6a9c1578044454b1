#include "headless_context.hpp"

#include <GL/osmesa.h>

#include "error.hpp"

namespace lightlab {

struct HeadlessContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesa needs a colour buffer to make a context current; drawing itself goes to FBOs.
  std::vector<unsigned char> dummy = std::vector<unsigned char>(4, 0);
};

HeadlessContext::HeadlessContext() : m_impl(std::make_unique<Impl>()) {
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
  m_impl->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (m_impl->context == nullptr) throw Error("OSMesa", "cannot create an OpenGL 3.3 core context");
  if (!OSMesaMakeCurrent(m_impl->context, m_impl->dummy.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(m_impl->context);
    throw Error("OSMesa", "cannot make the context current");
  }
}

HeadlessContext::~HeadlessContext() { OSMesaDestroyContext(m_impl->context); }

}  // namespace lightlab

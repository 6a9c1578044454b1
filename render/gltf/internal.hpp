#pragma once
// Makes the render/gltf/ headers private to the render library: they describe its loader's steps, not
// its interface (which is gltf_loader.hpp). The library alone compiles with LIGHTLAB_RENDER_INTERNAL.
#ifndef LIGHTLAB_RENDER_INTERNAL
#error "render/gltf/ headers are internal to the render library; include gltf_loader.hpp instead"
#endif

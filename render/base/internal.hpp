#pragma once
// Makes the headers of render/gltf/ and render/normals/ private to the render library: they describe its
// loader's steps and its normals kernels, not its interface (gltf_loader.hpp, normals.hpp). The library
// alone compiles with LIGHTLAB_RENDER_INTERNAL.
#ifndef LIGHTLAB_RENDER_INTERNAL
#error \
    "render/gltf/ and render/normals/ headers are internal to the render library; include its public headers"
#endif

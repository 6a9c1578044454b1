#include "gltf_loader.hpp"

#include "gltf_export.hpp"

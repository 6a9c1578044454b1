#include "normals.hpp"

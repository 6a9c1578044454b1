#include "gl.hpp"

#include "renderer.hpp"

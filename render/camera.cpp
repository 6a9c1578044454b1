#include "camera.hpp"

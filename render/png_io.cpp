#include "png_io.hpp"

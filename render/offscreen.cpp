#include "offscreen.hpp"

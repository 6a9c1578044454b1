#include "builtin_models.hpp"

// Must not compile: core/ is the bottom layer and cannot see the film of render/ (tests/layers).
#include "imphoton/core/vec.h"
#include "imphoton/render/film.h"

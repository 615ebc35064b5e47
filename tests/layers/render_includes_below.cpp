// Compiles: render/ sees every layer below it (the control of tests/layers).
#include "imphoton/core/vec.h"
#include "imphoton/integrators/cpim/cpim.h"
#include "imphoton/integrators/path_tracer.h"
#include "imphoton/render/film.h"

// Must not compile: integrators/ is below integrators/cpim/, which builds on it (tests/layers).
#include "imphoton/integrators/cpim/cpim.h"
#include "imphoton/integrators/path_tracer.h"

// Compiled as part of perception: planner is a floor up, so this must not compile.
#include "lookout/planner/profiles.hpp"

int layerProbeUpward() { return 0; }

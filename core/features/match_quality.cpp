// placeholder: implemented by the owner of this file
#include "features/match_quality.h"

// placeholder: implemented by the owner of this file
#include "features/pair_matching.h"

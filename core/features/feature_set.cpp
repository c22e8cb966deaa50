// placeholder: implemented by the owner of this file
#include "features/feature_set.h"

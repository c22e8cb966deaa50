// placeholder: implemented by the owner of this file
#include "features/klt_tracker.h"

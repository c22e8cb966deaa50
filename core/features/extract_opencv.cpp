// placeholder: implemented by the owner of this file
#include "features/extractor.h"

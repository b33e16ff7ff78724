#include "muscle/muscle_parameters.h"

// rigid — umbrella header: includes every public header of the library.
#pragma once

#include "rigid/common.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/so3.hpp"

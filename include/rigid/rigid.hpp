/// @file
/// rigid — umbrella header: includes every public header of the library.
#pragma once

#include "rigid/align.hpp"
#include "rigid/average.hpp"
#include "rigid/batch.hpp"
#include "rigid/chain.hpp"
#include "rigid/common.hpp"
#include "rigid/euler.hpp"
#include "rigid/io.hpp"
#include "rigid/kinematics.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/rigid_body.hpp"
#include "rigid/se2.hpp"
#include "rigid/se23.hpp"
#include "rigid/se3.hpp"
#include "rigid/sim3.hpp"
#include "rigid/slerp.hpp"
#include "rigid/so2.hpp"
#include "rigid/so3.hpp"
#include "rigid/spline.hpp"
#include "rigid/version.hpp"

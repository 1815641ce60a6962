// The Lie-group property suite (lie_group_suite.hpp) for every group of rigid: a new group
// joins with one entry in a list below (or test_lie_groups_extended.cpp's) and, if needed, a
// GroupSampler specialisation.
#include "lie_group_suite.hpp"

namespace rigid_test {

using LieGroups = ::testing::Types<rigid::SO3f, rigid::SO3d, rigid::SE3f, rigid::SE3d, rigid::SO2f,
                                   rigid::SO2d, rigid::SE2f, rigid::SE2d>;
INSTANTIATE_TYPED_TEST_SUITE_P(Rigid, LieGroupSuite, LieGroups, LieGroupNames);

}  // namespace rigid_test

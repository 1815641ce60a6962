// The Lie-group property suite (lie_group_suite.hpp) for Sim3 and SE23, in a translation unit of
// its own so that the suite's instantiations compile in parallel with test_lie_groups.cpp's.
#include "lie_group_suite.hpp"

namespace rigid_test {

using ExtendedLieGroups = ::testing::Types<rigid::Sim3f, rigid::Sim3d, rigid::SE23f, rigid::SE23d>;
INSTANTIATE_TYPED_TEST_SUITE_P(RigidExtended, LieGroupSuite, ExtendedLieGroups, LieGroupNames);

}  // namespace rigid_test

# CPack: the Debian package librigid-dev_<version>_all.deb (`cpack -G DEB` in the build
# directory). It holds what `cmake --install` installs under /usr: the headers, the CMake package
# (rigid::rigid, and the ceres component when the build found Ceres), rigid.pc, the licence and
# the documentation. Header-only, so architecture "all"; Eigen is its one dependency.
set(CPACK_PACKAGE_NAME "librigid-dev")
set(CPACK_PACKAGE_VENDOR "The rigid authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
# The CMake package, rigid.pc and the licence are found below the prefix: nothing outside it.
set(CPACK_SET_DESTDIR OFF)
# Only the default install component: the Python module (component "python", built when
# RIGID_BUILD_PYTHON is on) is architecture-dependent and belongs in no "_all" -dev package.
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};Unspecified;/")

set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # librigid-dev_<version>_all.deb
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "all")
set(CPACK_DEBIAN_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# Whoever builds the package for distribution sets the maintainer (-DRIGID_DEB_MAINTAINER=...).
set(RIGID_DEB_MAINTAINER "The rigid authors <rigid@example.org>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${RIGID_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
# The optional headers: rigid/ceres.hpp (find_package(rigid COMPONENTS ceres)) and rigid/fmt.hpp.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libceres-dev (>= 2.1), libfmt-dev (>= 9)")
# The Description field's extended text (its first line is CPACK_PACKAGE_DESCRIPTION_SUMMARY).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "SO3 and SE3 with exp/log maps and right Jacobians, Hamilton quaternions, all 12 Euler
sequences (Z-X-Y first) with exact gimbal-lock handling, angular-velocity kinematics, batch
SIMD kernels, averages and alignment, and Ceres manifolds. Use it with
find_package(rigid) and rigid::rigid in CMake, or pkg-config --cflags rigid.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)

include(CPack)

/// @file
/// rigid::batch — the SO3, SE3 and Euler-angle kernels over arrays of N elements.
//
// Every kernel takes its arrays as Eigen::Ref of a K x N column-major matrix, one element per
// column: K = 4 for rotations (the unit quaternion x, y, z, w: the memory of SO3<T>, see
// as_matrix), 7 for poses (qx, qy, qz, qw, tx, ty, tz; an SE3<T> stores 8 scalars, so a
// std::vector<SE3<T>> is viewed with OuterStride 8), 3 for points, rotation vectors and Euler
// angles (sequence order), 6 for twists (v, w), 9 for rotation matrices (the column-major
// 3x3 matrix). A Ref binds without a copy to a Matrix, a Map of the caller's buffer (any start
// address, any outer stride) or a block of columns; outputs must be writable (a const input
// that needs a copy, e.g. a row-major matrix, is copied). The group is named by the template
// argument, which also fixes the scalar (float or double):
//
//   rigid::batch::exp<rigid::SO3d>(w, q);           // 3xN rotation vectors -> 4xN quaternions
//   rigid::batch::log<rigid::SE3f>(poses, xi);      // 7xN poses -> 6xN twists
//   rigid::batch::to_quaternion<rigid::EulerZXYd>(angles, q);
//
// Results equal the scalar API (SO3::exp, SE3::log, Euler::to_quaternion, ...): the kernels
// evaluate the scalar's own formulas (bit for bit without FMA contraction, within 2 ulp of
// the result's norm with it), except where the scalar calls libm (atan in log, sin/cos in
// SE3 exp), whose polynomial replacements keep the results within 3 ulp, the bound derived
// in tests/test_batch.cpp, which compares every kernel on random and near-singular inputs
// (tests/CMakeLists.txt's rigid_tests_bitexact asserts the bit-for-bit agreement). An output may be
// the very same array as an input (in place, e.g. normalize, inverse, rotate of points into
// themselves); partially overlapping arrays are not supported. The column counts are
// checked (std::invalid_argument) once per call.
//
// How it is fast: the columns are staged block by block (detail::kBlock = 16) into
// structure-of-arrays buffers on the stack, and each kernel is a fixed-length loop over the
// block's lanes in plain scalar code without branches (selects on values; sin/cos/atan2 as
// the polynomials of detail/simd/trig.hpp; square roots by the SSE/AVX instructions), which
// the compiler vectorises. Inputs outside a polynomial's domain (|w| > pi for SO3 exp, angles
// beyond +-7 rad, Euler angles within a few ulp of gimbal lock, invalid matrices or
// quaternions) are rare; their lanes are recomputed by the scalar API after the block, so
// every case has exactly the scalar semantics. The SO3 and SE3 log, the SE3 exp and every
// Euler kernel run their lanes on vector registers themselves (detail::for_lanes:
// VecD for double, VecF for float, widened to VecD for the polynomials; GCC's and Clang's
// vector extensions): written as scalars, GCC leaves their selects as branches, and so the
// loops scalar, without AVX-512 and at -O2.
//
// Not every kernel is staged: where a column is only a few multiply-adds, moving it into the
// SoA buffers and back costs more than the arithmetic saves. Under AVX, SO3 compose,
// quaternion <-> matrix, rotate, and SE3 transform therefore work on contiguous columns in
// registers, 4 doubles or 8 floats a register (detail::AvxRegs: the transposes by
// blends of whole and broadcast loads, unpacks and in-lane shuffles), with the same formulas;
// strided arrays and the last columns take the SoA blocks (or, for SO3 compose, a plain
// column loop). Portable x86-64 builds compile these register kernels for AVX as well and
// run them where the CPU has it (but matrix -> quaternion), chosen at each call
// (detail/simd/dispatch.hpp, rigid::batch::Isa).
#pragma once

#include "rigid/batch/common.hpp"
#include "rigid/batch/euler.hpp"
#include "rigid/batch/se2.hpp"
#include "rigid/batch/se3.hpp"
#include "rigid/batch/so2.hpp"
#include "rigid/batch/so3.hpp"

#!/usr/bin/env python3
"""Writes the committed seed corpus fuzz/corpus/<harness>/ (small files, one case each).

The byte layouts follow the harnesses' decoders (fuzz_util.hpp Bytes::scalar): a number is a
selector byte then its payload; selector 0 = raw bits of the scalar type, 4 = table value
(index byte), 5 = k/64 for a signed byte k, 6 = table value nudged by k ulp. Re-run after
changing a decoder: python3 fuzz/make_corpus.py
"""
import math
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "corpus")

# Indices into Bytes::special's table (the second half of the index range negates).
T_ZERO, T_ONE, T_PI, T_HALF_PI, T_EPS, T_MIN, T_DENORM, T_MAX, T_INF, T_NAN = range(10)
NEG = 16


def raw(x, is_float=False):
    return bytes([0]) + (struct.pack("<f", x) if is_float else struct.pack("<d", x))


def special(i):
    return bytes([4, i])


def nudged(i, k):
    return bytes([6, i, k & 0xFF])


def write(harness, name, data):
    d = os.path.join(ROOT, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def scalars(values, is_float=False):
    return b"".join(raw(v, is_float) for v in values)


IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1]


def so3_from_matrix():
    h = "fuzz_so3_from_matrix"
    for ty, fl in ((0, False), (1, True)):
        t = "float" if fl else "double"
        write(h, f"identity_raw_{t}", bytes([ty, 0]) + scalars(IDENTITY, fl) + bytes([0]))
        nan = list(IDENTITY)
        nan[4] = math.nan
        write(h, f"nan_entry_{t}", bytes([ty, 0]) + scalars(nan, fl) + bytes([0]))
        inf = list(IDENTITY)
        inf[2] = math.inf
        write(h, f"inf_entry_{t}", bytes([ty, 0]) + scalars(inf, fl) + bytes([0]))
        # Half turn about x (near pi exactly), near-pi quaternion, and a reflection.
        write(h, f"half_turn_x_{t}", bytes([ty, 2, 2, 1, 1, 1, 0, 1, 1, 1, 0, 0]))
        write(h, f"reflection_{t}", bytes([ty, 2, 2, 1, 1, 1, 2, 1, 1, 1, 0, 0]))
        write(h, f"cyclic_permutation_{t}", bytes([ty, 2, 1, 1, 2, 2, 1, 1, 1, 2, 1, 0]))
        write(h, f"near_pi_quat_{t}", bytes([ty, 1]) + scalars([1e-7, 1, 1e-3, 0], fl) + bytes([0]))
        write(h, f"huge_quat_{t}", bytes([ty, 1]) + special(T_MAX) * 4 + bytes([0]))
        # Identity with 1 + eps in one entry (inside the tolerance), and a large tolerance.
        write(h, f"identity_nudged_{t}", bytes([ty, 0x14]) + bytes([2, 1, 1, 1, 2, 1, 1, 1, 2])
              + bytes([0]) + special(T_EPS) + bytes([0]))
        write(h, f"scaled_tol_half_{t}", bytes([ty, 0]) + scalars([1.2] + IDENTITY[1:], fl)
              + bytes([3]))


def so3_from_quaternion():
    h = "fuzz_so3_from_quaternion"
    for ty, fl in ((0, False), (1, True)):
        t = "float" if fl else "double"
        write(h, f"identity_{t}", bytes([ty]) + scalars([1, 0, 0, 0], fl))
        write(h, f"zero_{t}", bytes([ty]) + scalars([0, 0, 0, 0], fl))
        write(h, f"nan_{t}", bytes([ty]) + special(T_NAN) + scalars([0, 0, 0], fl))
        write(h, f"inf_{t}", bytes([ty]) + scalars([1, 0], fl) + special(T_INF) + scalars([0], fl))
        write(h, f"huge_{t}", bytes([ty]) + special(T_MAX) * 2 + special(NEG + T_MAX) * 2)
        write(h, f"denormal_{t}", bytes([ty]) + special(T_DENORM) + scalars([0, 0], fl)
              + special(T_DENORM))
        write(h, f"near_pi_w_tiny_{t}", bytes([ty]) + special(T_EPS) + scalars([0, 1, 1], fl))
        write(h, f"mixed_scales_{t}", bytes([ty]) + special(T_MAX) + special(T_DENORM)
              + special(T_MIN) + special(T_ONE))


def se3_from_matrix():
    h = "fuzz_se3_from_matrix"
    for ty, fl in ((0, False), (1, True)):
        t = "float" if fl else "double"
        cols = [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3]
        write(h, f"identity_translation_{t}", bytes([ty, 0]) + scalars(cols, fl))
        write(h, f"quat_huge_translation_{t}", bytes([ty, 1]) + scalars([0, 1, 0, 0], fl)
              + special(T_MAX) + special(NEG + T_MAX) + special(T_DENORM))
        write(h, f"bad_bottom_row_{t}", bytes([ty, 0x11]) + scalars([1, 0, 0, 0], fl)
              + scalars([0, 0, 0], fl) + bytes([3]) + scalars([1.5], fl))
        write(h, f"bottom_row_in_tol_{t}", bytes([ty, 0x31]) + scalars([1, 0, 0, 0], fl)
              + scalars([0, 0, 0], fl) + bytes([1]) + scalars([5e-4 if fl else 1e-9], fl))
        nan = list(cols)
        nan[10] = math.nan
        write(h, f"nan_translation_{t}", bytes([ty, 0]) + scalars(nan, fl))


def sim3_se23_from_matrix():
    h = "fuzz_sim3_se23_from_matrix"
    for ty, fl in ((0, False), (1, True)):
        t = "float" if fl else "double"
        # Sim3 (head bit 1 clear): a quaternion, a scale byte (2^(k - 8)), a translation.
        write(h, f"sim3_scaled_{t}", bytes([ty, 1]) + scalars([1, 0, 0, 0], fl) + bytes([10])
              + scalars([1, 2, 3], fl))
        write(h, f"sim3_half_turn_tiny_scale_{t}", bytes([ty, 1]) + scalars([0, 1, 0, 0], fl)
              + bytes([0]) + special(T_MAX) + scalars([0, 0], fl))
        neg = [-2, 0, 0, 0, -2, 0, 0, 0, -2, 0, 0, 0]
        write(h, f"sim3_negative_scale_{t}", bytes([ty, 0]) + scalars(neg, fl))
        aniso = [1, 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0]
        write(h, f"sim3_anisotropic_{t}", bytes([ty, 0]) + scalars(aniso, fl))
        write(h, f"sim3_zero_block_{t}", bytes([ty, 0]) + scalars([0] * 12, fl))
        write(h, f"sim3_bad_bottom_row_{t}", bytes([ty, 0x11]) + scalars([1, 0, 0, 0], fl)
              + bytes([8]) + scalars([0, 0, 0], fl) + bytes([3]) + scalars([1.5], fl))
        # SE23 (head bit 1 set): a quaternion, then velocity and position.
        write(h, f"se23_identity_{t}", bytes([ty | 2, 1]) + scalars([1, 0, 0, 0], fl)
              + scalars([1, 2, 3, 4, 5, 6], fl))
        write(h, f"se23_huge_columns_{t}", bytes([ty | 2, 1]) + scalars([0, 0, 1, 0], fl)
              + special(T_MAX) + special(NEG + T_MAX) + special(T_DENORM) + scalars([0, 0, 0], fl))
        write(h, f"se23_swapped_bottom_{t}", bytes([ty | 2, 0x11]) + scalars([1, 0, 0, 0], fl)
              + scalars([0] * 6, fl) + bytes([6]) + scalars([1], fl))
        nan = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, math.nan, 0, 0, 0, 0]
        write(h, f"se23_nan_velocity_{t}", bytes([ty | 2, 0]) + scalars(nan, fl))
def se2_from_matrix():
    h = "fuzz_se2_from_matrix"
    for ty, fl in ((0, False), (1, True)):
        t = "float" if fl else "double"
        cols = [1, 0, 0, 1, 2, 3]
        write(h, f"identity_translation_{t}", bytes([ty, 0]) + scalars(cols, fl))
        write(h, f"half_turn_{t}", bytes([ty, 0]) + scalars([-1, 0, 0, -1, 0.5, -0.5], fl))
        write(h, f"reflection_{t}", bytes([ty, 0]) + scalars([1, 0, 0, -1, 0, 0], fl))
        write(h, f"scaled_{t}", bytes([ty, 0x20]) + scalars([1.0005, 0, 0, 1.0005, 0, 0], fl))
        write(h, f"angle_pi_huge_translation_{t}", bytes([ty, 1]) + special(T_PI)
              + special(T_MAX) + special(NEG + T_DENORM))
        write(h, f"angle_tiny_{t}", bytes([ty, 1]) + special(T_DENORM) + scalars([1, 2], fl))
        write(h, f"bad_bottom_row_{t}", bytes([ty, 0x11]) + scalars([0.3, 1, 1], fl) + bytes([1])
              + scalars([1.5], fl))
        write(h, f"bottom_row_in_tol_{t}", bytes([ty, 0x31]) + scalars([0.3, 1, 1], fl)
              + bytes([2]) + scalars([1 + (5e-4 if fl else 1e-9)], fl))
        nan = list(cols)
        nan[4] = math.nan
        write(h, f"nan_translation_{t}", bytes([ty, 0]) + scalars(nan, fl))


def euler():
    h = "fuzz_euler"
    names = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
    for s, name in enumerate(names):
        proper = name[0] == name[2]
        for fl in (False, True):
            t = "float" if fl else "double"
            head = bytes([s | (0x80 if fl else 0)])
            write(h, f"{name}_quat_identity_{t}", head + bytes([0]) + scalars([1, 0, 0, 0], fl))
            # The lock: be = +-pi/2 (Tait-Bryan) or 0 / pi (proper), and one ulp beside it.
            lock = [special(T_ZERO), special(T_PI)] if proper else [special(T_HALF_PI),
                                                                  special(NEG + T_HALF_PI)]
            for k, be in enumerate(lock):
                write(h, f"{name}_angles_lock{k}_{t}", head + bytes([3]) + scalars([0.3], fl) + be
                      + scalars([0.2], fl))
            near = nudged(T_PI if proper else T_HALF_PI, 1)
            write(h, f"{name}_angles_near_lock_{t}", head + bytes([3]) + scalars([-2.5], fl) + near
                  + scalars([3.0], fl))
            write(h, f"{name}_matrix_nan_{t}", head + bytes([1]) + special(T_NAN)
                  + scalars(IDENTITY[1:], fl))
            write(h, f"{name}_quat_w_zero_{t}", head + bytes([4]) + scalars([0, 1, 1, 0], fl))


def parse_numbers():
    h = "fuzz_parse_numbers"
    for i, text in enumerate(["1.5", "-0", "nan", "-inf", "1e-320", "1e309", "0x1.8p1",
                              "1, 2, 3", " \t,\r", "abc", "+.5e-3", "0.30000000000000004",
                              "4.9406564584124654e-324", "1.7976931348623157e308",
                              "1" * 130]):
        write(h, f"seed_{i:02d}", text.encode())
    write(h, "double_bits_pi", struct.pack("<d", math.pi))


if __name__ == "__main__":
    if os.path.isdir(ROOT):
        shutil.rmtree(ROOT)
    so3_from_matrix()
    so3_from_quaternion()
    se3_from_matrix()
    sim3_se23_from_matrix()
    se2_from_matrix()
    euler()
    parse_numbers()
    for d in sorted(os.listdir(ROOT)):
        print(d, len(os.listdir(os.path.join(ROOT, d))), "seeds")

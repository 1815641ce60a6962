# The accuracy table: every kernel against a 113-bit reference
# (Boost.Multiprecision, header-only), printed as a table; fails when a row exceeds its bound.
find_package(Boost 1.71 REQUIRED)

add_executable(rigid_accuracy accuracy.cpp)
target_link_libraries(rigid_accuracy PRIVATE rigid::rigid rigid_warnings Boost::headers)

# Run time: ~1 s optimised, ~20 s of CPU in the Debug + ASan/UBSan dev build. For a denser
# sweep run the binary with --scale K (or RIGID_ACCURACY_SCALE=K), --verbose for one row per
# Euler sequence.
add_test(NAME accuracy COMMAND rigid_accuracy)
set_tests_properties(accuracy PROPERTIES LABELS accuracy TIMEOUT 300)

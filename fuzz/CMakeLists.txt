# libFuzzer harnesses (Clang only: -fsanitize=fuzzer; Debian libclang-rt-14-dev). Each is an
# executable built with AddressSanitizer and UndefinedBehaviorSanitizer; a failed property
# traps, a sanitizer finding aborts, and libFuzzer saves the input as crash-<hash>.
# Build with the `fuzz` preset; run as .ci/run does, e.g.
#   build/fuzz/fuzz/fuzz_euler -max_total_time=60 -timeout=5 build/fuzz/corpus/fuzz_euler \
#       fuzz/corpus/fuzz_euler
# (new inputs go to the first directory, in the build tree; the committed seeds are read only).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RIGID_BUILD_FUZZERS needs Clang (libFuzzer); use the `fuzz` preset")
endif()

set(RIGID_FUZZ_SANITIZERS "-fsanitize=fuzzer,address,undefined;-fno-sanitize-recover=all")
set(RIGID_FUZZERS
    fuzz_so3_from_matrix
    fuzz_so3_from_quaternion
    fuzz_se3_from_matrix
    fuzz_se2_from_matrix
    fuzz_sim3_se23_from_matrix
    fuzz_euler
    fuzz_parse_numbers)
foreach(name IN LISTS RIGID_FUZZERS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rigid::rigid rigid_warnings)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                             "${PROJECT_SOURCE_DIR}/examples")
  target_compile_options(${name} PRIVATE ${RIGID_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE ${RIGID_FUZZ_SANITIZERS})
endforeach()
add_custom_target(rigid_fuzzers DEPENDS ${RIGID_FUZZERS})

// rigid — internal: which register code the batch kernels run. In builds for an AVX target the
// choice is made at compile time (the tiers of detail/simd/lanes.hpp). In portable x86-64
// builds (RIGID_DETAIL_DISPATCH) the AVX register kernels are compiled for AVX as functions of
// their own, and each batch call reads one level: the highest the CPU supports, unless lowered
// by rigid::batch::set_isa or the environment variable RIGID_BATCH_ISA (read at the first
// call). The selector is the library's own (no ifunc): one relaxed atomic load a call.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rigid/common.hpp"
#include "rigid/detail/simd/lanes.hpp"

/// The attributes of the functions of the AVX register tier: nothing in builds for an AVX
/// target; under RIGID_DETAIL_DISPATCH the AVX target, so that they compile (and inline into
/// one another) in a build whose target lacks it. RIGID_DETAIL_AVX_INLINE marks the small
/// helpers (forced inline), RIGID_DETAIL_AVX_FN the members of AvxRegs (inlined at the
/// compiler's choice, as in builds for an AVX target), RIGID_DETAIL_AVX_LOOP the loops that
/// the batch kernels call (under dispatch out of line, with everything inlined into them).
#if RIGID_DETAIL_DISPATCH
#define RIGID_DETAIL_AVX_FN __attribute__((target("avx")))
#define RIGID_DETAIL_AVX_INLINE inline __attribute__((target("avx"), always_inline))
#define RIGID_DETAIL_AVX_LOOP inline __attribute__((target("avx"), flatten))
#else
#define RIGID_DETAIL_AVX_FN
#define RIGID_DETAIL_AVX_INLINE EIGEN_ALWAYS_INLINE
#define RIGID_DETAIL_AVX_LOOP EIGEN_ALWAYS_INLINE
#endif

namespace rigid::detail {

/// The levels of register code: the build target's own (SSE2 on x86-64), and the 256-bit AVX
/// register kernels (detail/arch/avx.hpp). The values of rigid::batch::Isa.
inline constexpr int kIsaBaseline = 0;
inline constexpr int kIsaAvx = 1;

/// The name of a level, as RIGID_BATCH_ISA spells it.
inline const char* isa_name(int level) noexcept { return level == kIsaAvx ? "avx" : "baseline"; }

/// The highest level this build can run on this CPU: fixed by the target without dispatch;
/// with dispatch kIsaAvx where the CPU and the operating system support AVX (cpuid and the
/// saved register state, as __builtin_cpu_supports tests them).
inline int isa_supported() noexcept {
#if RIGID_DETAIL_DISPATCH
  static const int level = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") ? kIsaAvx : kIsaBaseline;
  }();
  return level;
#else
  return RIGID_DETAIL_AVX ? kIsaAvx : kIsaBaseline;
#endif
}

/// Why `level` cannot run here (empty when it can): an unknown level; without dispatch any
/// other than the compiled one; one above what this CPU supports.
inline std::string isa_unavailable(int level) {
  if (level != kIsaBaseline && level != kIsaAvx)
    return "unknown instruction-set level " + std::to_string(level) +
           "; expected rigid::batch::Isa::baseline or Isa::avx";
  if (!RIGID_DETAIL_DISPATCH && level != isa_supported())
    return std::string(isa_name(level)) + " requested, but this build's batch kernels are " +
           "compiled for " + isa_name(isa_supported()) +
           " by its target flags; choosing at run time needs a build for a target without "
           "AVX (no -mavx, -march) and without RIGID_NO_DISPATCH";
  if (level > isa_supported())
    return std::string(isa_name(level)) +
           " requested, but this CPU does not support it; expected baseline";
  return {};
}

/// Throws std::invalid_argument, starting with `who`, unless level can run here.
inline void check_isa(int level, const std::string& who) {
  const std::string why = isa_unavailable(level);
  if (!why.empty()) RIGID_THROW(std::invalid_argument, who + ": " + why);
}

/// The level RIGID_BATCH_ISA asks for (baseline or avx; unset or empty: the highest supported),
/// read under dispatch only (other builds have one level). A value that names no level, or one
/// this CPU cannot run, gives the baseline level, which runs everywhere, and its reason in
/// *error (if given): the kernels keep their error contracts, and active_isa reports it.
inline int isa_from_environment(std::string* error) {
  const int best = isa_supported();
  if (!RIGID_DETAIL_DISPATCH) return best;
  const char* e = std::getenv("RIGID_BATCH_ISA");
  if (e == nullptr || *e == '\0') return best;
  const int level =
      std::strcmp(e, "baseline") == 0 ? kIsaBaseline : (std::strcmp(e, "avx") == 0 ? kIsaAvx : -1);
  if (level >= 0 && level <= best) return level;
  if (error != nullptr)
    *error = std::string("RIGID_BATCH_ISA=") + e + ": " +
             (level < 0 ? "expected baseline or avx (or unset)" : isa_unavailable(level));
  return kIsaBaseline;
}

/// The chosen level: -1 until the first call reads the environment or set_isa sets it.
inline std::atomic<int>& isa_choice() noexcept {
  static std::atomic<int> choice{-1};
  return choice;
}

/// Whether set_isa has chosen the level (which then overrides the environment).
inline std::atomic<bool>& isa_set_by_call() noexcept {
  static std::atomic<bool> set{false};
  return set;
}

/// The level the batch kernels run at now.
inline int isa_active() noexcept {
  int level = isa_choice().load(std::memory_order_relaxed);
  if (level < 0) {
    level = isa_from_environment(nullptr);
    isa_choice().store(level, std::memory_order_relaxed);
  }
  return level;
}

/// Whether the batch kernels take their AVX register tier now: a constant without dispatch.
EIGEN_ALWAYS_INLINE bool avx_regs_enabled() noexcept {
#if RIGID_DETAIL_DISPATCH
  return isa_active() == kIsaAvx;
#else
  return RIGID_DETAIL_AVX != 0;
#endif
}

}  // namespace rigid::detail

/// @file
/// rigid — {fmt} formatters (optional: needs the fmt library, e.g. Debian's libfmt-dev; not
/// included by rigid/rigid.hpp). Every type that prints through operator<< (Quaternion, SO3,
/// SE3, AxisAngle, the Euler types, SO2, SE2, Sim3 and SE23 when their headers are included,
/// and the Maps of the groups) formats in the same text form,
/// "Name(label: value, ...)" (rigid/io.hpp), with the format spec applied to each scalar:
///   fmt::format("{}", R)      // SO3(w: 0.8775825618903728, x: 0, y: 0, z: 0.479425538604203)
///   fmt::format("{:.3f}", R)  // SO3(w: 0.878, x: 0.000, y: 0.000, z: 0.479)
/// The empty spec writes fmt's shortest round-trip form of each scalar, which
/// rigid::from_string reads back bit for bit.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <type_traits>

#include "rigid/euler.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace fmt {

/// @addtogroup common
/// @{

/// The fmt::formatter of every rigid type with a text form (see this header's comment): the
/// format spec is parsed by the scalar's own formatter and applied to every value.
template <class X>
struct formatter<X, char, std::enable_if_t<rigid::detail::has_text_form_v<X>>> {
  /// The text form of X (of its plain group for a Map).
  using Form = rigid::detail::text_form<rigid::detail::text_plain_t<X>>;

  /// Parses the spec ("", ".3f", "+.6e", ...) as the scalar's formatter does.
  constexpr auto parse(fmt::format_parse_context& ctx) -> decltype(ctx.begin()) {
    return scalar_.parse(ctx);
  }

  /// Writes "Name(label: value, ...)", each value formatted with the parsed spec.
  template <class FormatContext>
  auto format(const X& x, FormatContext& ctx) const -> decltype(ctx.out()) {
    const auto v = Form::values(x);
    auto out = fmt::format_to(ctx.out(), "{}(", Form::name);
    for (std::size_t i = 0; i < v.size(); ++i) {
      out = fmt::format_to(out, "{}{}: ", i == 0 ? "" : ", ", Form::labels[i]);
      ctx.advance_to(out);
      out = scalar_.format(v[i], ctx);
    }
    *out++ = ')';
    return out;
  }

 private:
  fmt::formatter<typename Form::Scalar, char> scalar_;
};

/// @}

}  // namespace fmt

// rigid — text input and output: every type that prints (Quaternion, SO3, SE3, SO2, SE2, Sim3,
// SE23, AxisAngle, the Euler types, and the Maps of the groups) has one text form,
// "Name(label: value, ...)", e.g.
//   SO3(w: 1, x: 0, y: 0, z: 0)
//   SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: 3)
//   EulerZXY(al: 0.5, be: -0.25, ga: 1)
//   AxisAngle(x: 0, y: 0, z: 1, angle: 0.5)
//   Quaternion(w: 1, x: 2, y: 3, z: 4)
//   SO2(c: 1, s: 0)
//   SE2(c: 1, s: 0, tx: 1, ty: 2)
//   Sim3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: 3, s: 1, sigma: 0)
//   SE23(qw: 1, qx: 0, qy: 0, qz: 0, vx: 1, vy: 2, vz: 3, px: 4, py: 5, pz: 6)
// written by operator<< (declared with each type, the stream's precision and flags) and read
// back here, validated by the type's own rules. Printed with
// std::numeric_limits<T>::max_digits10 digits (to_string's default), the text reads back bit
// for bit.
#pragma once

#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/io.hpp"

namespace rigid {

/// The text form of x (see this header's comment) with `precision` significant digits;
/// by default std::numeric_limits<Scalar>::max_digits10, with which from_string<X> returns
/// the same bits. X is Quaternion, a group (SO3, SE3, SO2, SE2, Sim3, SE23), AxisAngle, an
/// Euler type, or a Map of a group.
template <class X, std::enable_if_t<detail::has_text_form_v<X>, int> = 0>
std::string to_string(
    const X& x, int precision = std::numeric_limits<
                    typename detail::text_form<detail::text_plain_t<X>>::Scalar>::max_digits10) {
  std::ostringstream os;
  os.precision(precision);
  detail::write_text(os, x);
  return os.str();
}

/// G (Quaternion<T>, a group SO3<T>, SE3<T>, SO2<T>, SE2<T>, Sim3<T>, SE23<T>, AxisAngle<T> or
/// an Euler type, T float, double or long double) from its text form, or an empty optional where
/// from_string throws. Numbers are read exactly (the nearest T, locale-independent), in decimal, as
/// inf or nan, or as std::hexfloat writes them.
template <class G>
std::optional<G> try_from_string(std::string_view text) {
  static_assert(detail::has_text_form_v<G>, "rigid::try_from_string: G has no text form");
  std::string why;
  return detail::read_text<G>(text, why);
}

/// G from its text form (as try_from_string). Throws std::invalid_argument naming what was
/// wrong and where, and the form expected: a malformed text, a number out of T's range, or
/// values G's own validation rejects (SO3, SE3, Sim3, SE23: a quaternion with a non-finite
/// component or a norm further than default_tolerance<T>() from 1, which is normalised otherwise
/// and kept bit for bit when it is unit to 8 epsilon; SO2, SE2: the same for the complex number
/// (c, s); SE3, SE2, Sim3: a non-finite translation; SE23: a non-finite velocity or position;
/// Sim3: s not finite and > 0, sigma not finite, or |log s - sigma| > default_tolerance<T>();
/// Euler: a non-finite angle; AxisAngle: non-finite values or an axis not unit to
/// default_tolerance<T>()).
template <class G>
G from_string(std::string_view text) {
  static_assert(detail::has_text_form_v<G>, "rigid::from_string: G has no text form");
  std::string why;
  if (auto g = detail::read_text<G>(text, why)) return *g;
  RIGID_THROW(std::invalid_argument,
              "rigid::from_string<" + std::string(detail::text_form<G>::name) + ">: " + why);
}

/// Reads one text form from the stream: leading white space, then up to and including the
/// first ')'. On a malformed or invalid text the stream's failbit is set and g is left
/// unchanged (from_string gives the reason).
template <class G,
          std::enable_if_t<detail::has_text_form_v<G> && std::is_same_v<detail::text_plain_t<G>, G>,
                           int> = 0>
std::istream& operator>>(std::istream& is, G& g) {
  std::string text;
  std::istream::sentry sentry(is);  // skips white space
  if (!sentry) return is;
  char c = 0;
  while (text.size() < 4096 && is.get(c)) {
    text.push_back(c);
    if (c == ')') break;
  }
  std::string why;
  if (auto parsed = detail::read_text<G>(text, why))
    g = *parsed;
  else
    is.setstate(std::ios_base::failbit);
  return is;
}

}  // namespace rigid

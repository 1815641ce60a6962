// rigid — internal: the one text form of every type that prints, "Name(label: value, ...)",
// written with a stream's precision and flags and read back (rigid/io.hpp, rigid/fmt.hpp).
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "rigid/common.hpp"

namespace rigid::detail {

/// How the text form of the type G reads and which factory validates it. Specialised next to
/// each type that prints (see CONTRIBUTING.md, "Adding a group"), with:
/// - `using Scalar`; `static constexpr const char* name` (the text before the parenthesis);
/// - `static constexpr std::array<const char*, N> labels` (the field names, in text order);
/// - `template <class X> static std::array<Scalar, N> values(const X& g)`: the fields of g (X
///   is G or a Map of G);
/// - `static std::optional<G> make(const std::array<Scalar, N>& v, std::string& why)`: G from
///   the fields, exactly (no rounding of a valid value), or empty with `why` set to what is
///   wrong and what is expected.
template <class G>
struct text_form;

/// The plain type whose text form X prints: X::Plain for a group or its Map, else X.
template <class X, class = void>
struct text_plain {
  using type = X;
};
template <class X>
struct text_plain<X, std::void_t<typename X::Plain>> {
  using type = typename X::Plain;
};
template <class X>
using text_plain_t = typename text_plain<std::remove_cv_t<X>>::type;

/// True when X (or the plain type of a Map X) has a text form.
template <class X, class = void>
struct has_text_form : std::false_type {};
template <class X>
struct has_text_form<X, std::void_t<decltype(text_form<text_plain_t<X>>::name)>> : std::true_type {
};
template <class X>
inline constexpr bool has_text_form_v = has_text_form<X>::value;

/// Writes x as "Name(label: value, ...)", each value through `os << value` with the stream's
/// precision, flags and locale. Formatted into one string first, so that a field width set on
/// os (std::setw) applies to the whole text, as for a scalar.
template <class X>
std::ostream& write_text(std::ostream& os, const X& x) {
  using Form = text_form<text_plain_t<X>>;
  const auto v = Form::values(x);
  std::ostringstream s;
  s.copyfmt(os);
  s.width(0);
  s << Form::name << '(';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i != 0) s << ", ";
    s << Form::labels[i] << ": " << v[i];
  }
  s << ')';
  return os << s.str();
}

/// The text form with a placeholder for each value, for messages: "SO3(w: <number>, ...)".
template <class G>
std::string text_template() {
  using Form = text_form<G>;
  std::string s = std::string(Form::name) + "(";
  for (std::size_t i = 0; i < Form::labels.size(); ++i) {
    if (i != 0) s += ", ";
    s += std::string(Form::labels[i]) + ": <number>";
  }
  return s + ")";
}

/// Reads one number of the builtin floating type T at the start of [p, last): an optional
/// sign, then what std::from_chars reads in the general format (decimal, exponent, inf,
/// nan), or "0x" and a hexadecimal float (std::hexfloat's output). Locale-independent and
/// exact: the nearest T, so a number printed with max_digits10 digits reads back bit for bit.
/// Returns the end of the number, or nullptr with `why` set.
template <class T>
const char* read_number(const char* p, const char* last, T& out, std::string& why) {
  static_assert(std::is_floating_point_v<T>,
                "rigid: text is read into float, double or long double");
  bool negative = false;
  if (p != last && (*p == '+' || *p == '-')) negative = *p++ == '-';
  std::chars_format format = std::chars_format::general;
  if (last - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    p += 2;
    format = std::chars_format::hex;
  }
  if (p != last && (*p == '+' || *p == '-')) {
    why = "a second sign";
    return nullptr;
  }
  T v{};
  auto r = std::from_chars(p, last, v, format);
  if (r.ec == std::errc::result_out_of_range) {
    // An underflow is not an error here: the nearest T is a subnormal or zero. libstdc++
    // reports it (for long double at every subnormal) as out of range; the C library's strto*
    // on the same characters returns the correctly rounded value, tells overflow by
    // HUGE_VAL, and must end where from_chars did (a decimal comma of the C locale does not).
    const std::string number =
        (format == std::chars_format::hex ? "0x" : "") + std::string(p, r.ptr);
    char* end = nullptr;
    if constexpr (std::is_same_v<T, float>)
      v = std::strtof(number.c_str(), &end);
    else if constexpr (std::is_same_v<T, double>)
      v = std::strtod(number.c_str(), &end);
    else
      v = std::strtold(number.c_str(), &end);
    if (end != number.c_str() + number.size() || !(std::abs(v) < std::numeric_limits<T>::min())) {
      why = "a number out of the range of the scalar type";
      return nullptr;
    }
    r.ec = std::errc();
  }
  if (r.ec != std::errc()) {
    why = "no number";
    return nullptr;
  }
  out = negative ? -v : v;
  return r.ptr;
}

/// G from its text form; empty with `why` set to what was wrong (and where) and what was
/// expected. Spaces are allowed around every token; nothing may follow the closing parenthesis
/// but spaces.
template <class G>
std::optional<G> read_text(std::string_view text, std::string& why) {
  using Form = text_form<G>;
  using T = typename Form::Scalar;
  const char* const first = text.data();
  const char* const last = first + text.size();
  const char* p = first;
  auto skip_space = [&] {
    while (p != last && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
  };
  auto fail = [&](const std::string& what) {
    why = what + " at offset " + std::to_string(p - first) + " of \"" + std::string(text) +
          "\"; expected " + text_template<G>();
    return std::optional<G>();
  };
  auto expect = [&](std::string_view token) {
    skip_space();
    if (static_cast<std::size_t>(last - p) < token.size() ||
        std::string_view(p, token.size()) != token)
      return false;
    p += token.size();
    return true;
  };
  if (!expect(Form::name)) return fail(std::string("no '") + Form::name + "'");
  if (!expect("(")) return fail("no '(' after the name");
  std::array<T, Form::labels.size()> v{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i != 0 && !expect(",")) return fail(std::string("no ',' before '") + Form::labels[i] + "'");
    if (!expect(Form::labels[i]) || !expect(":"))
      return fail(std::string("no '") + Form::labels[i] + ":'");
    skip_space();
    std::string number_why;
    const char* end = read_number(p, last, v[i], number_why);
    if (end == nullptr) return fail(number_why + " for '" + Form::labels[i] + "'");
    p = end;
  }
  if (!expect(")")) return fail("no ')' after the last value");
  skip_space();
  if (p != last) return fail("text after ')'");
  std::string invalid;
  auto g = Form::make(v, invalid);
  if (!g) why = invalid + " in \"" + std::string(text) + "\"";
  return g;
}

/// "finite" check of a field array, for the make() of the text forms.
template <class T, std::size_t N>
bool all_finite(const std::array<T, N>& v) noexcept {
  using std::isfinite;
  for (const T& x : v)
    if (!isfinite(x)) return false;
  return true;
}

/// The unit vector v of a group's text form (a quaternion, a complex number), validated with
/// the tolerance of the group's from_matrix: finite, and |v| within default_tolerance of 1 (a
/// value printed with too few digits falls outside). Kept bit for bit when |v|^2 is within 8
/// epsilon of 1, as every unit vector a group holds is (normalised, or corrected to first order
/// by the products); divided by |v| otherwise. Empty, with `why` set to
/// "rigid::<group>: a non-finite <part> component" or "...: the <whole> has norm |v|", then
/// "; expected <expected> (norm 1 to within ...)", when invalid.
template <class T, std::size_t N>
std::optional<std::array<T, N>> text_unit_vector(std::array<T, N> v, const char* group,
                                                 const char* part, const char* whole,
                                                 const char* expected, std::string& why) {
  using std::abs;
  using std::sqrt;
  T n2 = v[0] * v[0];
  for (std::size_t i = 1; i < N; ++i) n2 += v[i] * v[i];
  const T n = sqrt(n2);
  if (!all_finite(v) || !(abs(n - T(1)) <= default_tolerance<T>())) {
    std::ostringstream os;
    os << "rigid::" << group << ": ";
    if (!all_finite(v))
      os << "a non-finite " << part << " component";
    else
      os << "the " << whole << " has norm " << n;
    os << "; expected " << expected << " (norm 1 to within " << default_tolerance<T>() << ")";
    why = os.str();
    return std::nullopt;
  }
  if (abs(n2 - T(1)) <= T(8) * epsilon<T>()) return v;
  for (T& x : v) x /= n;
  return v;
}

/// The unit quaternion (x, y, z, w) of a group's text form (SO3, SE3, Sim3, SE23), validated as
/// SO3::from_quaternion with the tolerance of SO3::from_matrix (text_unit_vector).
template <class T>
std::optional<std::array<T, 4>> text_unit_quaternion(T x, T y, T z, T w, const char* group,
                                                     std::string& why) {
  return text_unit_vector(std::array<T, 4>{x, y, z, w}, group, "quaternion", "quaternion",
                          "a unit quaternion", why);
}

/// The unit complex number (c, s) = (cos t, sin t) of a planar group's text form (SO2, SE2),
/// validated as a quaternion is (text_unit_vector).
template <class T>
std::optional<std::array<T, 2>> text_unit_complex(T c, T s, const char* group, std::string& why) {
  return text_unit_vector(std::array<T, 2>{c, s}, group, "complex", "complex number (c, s)",
                          "a unit complex number (cos t, sin t)", why);
}

/// The text fields of g, an element of a group with N stored scalars or a view of one: its
/// scalars in storage order, except that a leading unit quaternion, stored (x, y, z, w), is
/// written w first (QuaternionFirst), as the text of every quaternion is.
template <std::size_t N, bool QuaternionFirst, class X>
std::array<typename X::Scalar, N> group_text_fields(const X& g) {
  const auto& c = g.coeffs();
  std::array<typename X::Scalar, N> v;
  for (std::size_t i = 0; i < N; ++i) v[i] = c[static_cast<Eigen::Index>(i)];
  if constexpr (QuaternionFirst) std::rotate(v.begin(), v.begin() + 3, v.begin() + 4);
  return v;
}

/// The element of the group G whose text fields are v (in group_text_fields' order), its unit
/// part u (the quaternion or complex number, validated, in storage order) given: u, then the
/// fields past it as written, which text and storage order alike.
template <class G, class T, std::size_t K, std::size_t N>
G group_from_text_fields(const std::array<T, K>& u, const std::array<T, N>& v) noexcept {
  static_assert(K <= N, "the unit part is a part of the fields");
  G g;
  T* d = g.data();
  for (std::size_t i = 0; i < K; ++i) d[i] = u[i];
  for (std::size_t i = K; i < N; ++i) d[i] = v[i];
  return g;
}

/// A finite vector field of a text form (a translation, velocity, position): true, or false
/// with `why` set to "rigid::<group>: a non-finite <what> component; expected a finite <what>".
template <class T, std::size_t N>
bool text_finite_vector(const std::array<T, N>& v, const char* group, const char* what,
                        std::string& why) {
  if (all_finite(v)) return true;
  why = std::string("rigid::") + group + ": a non-finite " + what +
        " component; expected a finite " + what;
  return false;
}

}  // namespace rigid::detail

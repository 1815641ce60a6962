// rigid — internal: the one storage mechanism of the views Eigen::Map<G, Options> and
// Eigen::Map<const G, Options> of every group G (SO3, SE3, SO2, SE2, Sim3, SE23), and the
// traits that give a view the scalar type of its group.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <type_traits>

namespace rigid::detail {

/// What the storage bases (SO3Base, SE3Base, ...) read from the class Derived that holds the
/// scalars: `Scalar`. Specialised for each owning group next to it, and for every Map below.
template <class Derived>
struct traits;

/// A view of G (const or not) has the scalar type of G.
template <class G, int Options>
struct traits<Eigen::Map<G, Options>> {
  using Scalar = typename traits<std::remove_const_t<G>>::Scalar;
};

/// The group G and the Options of a view Eigen::Map<G, Options> (G const for a read-only view).
template <class View>
struct map_view;
template <class G, int Options>
struct map_view<Eigen::Map<G, Options>> {
  using Group = G;
  static constexpr int options = Options;
};

/// The storage of the group view Derived = Eigen::Map<G, Options> or Eigen::Map<const G,
/// Options>, between Derived and its operations Base<Derived> (G's mutable base for a Map<G>,
/// G's read-only base for a Map<const G>): an Eigen::Map, with the view's Options (alignment),
/// over the Base::num_parameters scalars of G in G's storage order.
///
/// - `Coeffs`: that Eigen::Map (of const scalars for a read-only view); `coeffs()` returns it,
///   writable through a mutable view, so that a write through the view edits the memory.
/// - The constructor takes the pointer to the first scalar; the memory must outlive the view.
/// - Copy construction gives another view of the same memory (it copies the pointer).
/// - Assignment (from any element of the same group: an owned G, a Map of any Options, a
///   const Map) copies the values into the mapped memory and never rebinds the view; a
///   read-only view is not assignable.
/// All of it is noexcept but the copy constructor, which is Eigen::Map's.
template <class Derived, template <class> class Base>
class MappedCoeffs : public Base<Derived> {
  // Private names that the bases do not use: a view keeps every public name of its bases
  // (Scalar, T, Plain, ...) as they declare it.
  using Operations = Base<Derived>;
  using MappedScalar = typename Operations::Scalar;
  static constexpr bool read_only = std::is_const_v<typename map_view<Derived>::Group>;
  static constexpr int size = Operations::num_parameters;

 public:
  /// The mapped scalars: an Eigen::Map over num_parameters scalars, with the view's Options.
  using Coeffs =
      Eigen::Map<std::conditional_t<read_only, const Eigen::Matrix<MappedScalar, size, 1>,
                                    Eigen::Matrix<MappedScalar, size, 1>>,
                 map_view<Derived>::options>;

  /// Views the scalars at data; the memory must outlive the view.
  explicit MappedCoeffs(
      std::conditional_t<read_only, const MappedScalar*, MappedScalar*> data) noexcept
      : coeffs_(data) {}
  /// Another view of the same memory (copies the pointer, not the values).
  MappedCoeffs(const MappedCoeffs&) = default;
  /// Copies the values of o into the mapped memory (not a rebinding of the view).
  MappedCoeffs& operator=(const MappedCoeffs& o) noexcept {
    static_assert(!read_only, "a read-only view (Eigen::Map<const G>) is not assignable");
    coeffs_ = o.coeffs_;
    return *this;
  }
  /// Copies o, an element of the same group (owned, or a view of any Options), into the mapped
  /// memory.
  template <class Other, class OtherPlain = typename Other::Plain,
            std::enable_if_t<std::is_same_v<OtherPlain, typename Operations::Plain> && !read_only,
                             int> = 0>
  Derived& operator=(const Other& o) noexcept {
    coeffs_ = o.coeffs();
    return static_cast<Derived&>(*this);
  }

  /// The mapped scalars.
  const Coeffs& coeffs() const noexcept { return coeffs_; }
  /// The mapped scalars, writable (a mutable view only).
  template <bool Writable = !read_only, std::enable_if_t<Writable, int> = 0>
  Coeffs& coeffs() noexcept {
    return coeffs_;
  }

 private:
  Coeffs coeffs_;
};

}  // namespace rigid::detail

// One table of fields per bound data class (Problem, Options, Obstacle) defines its constructor
// (calls.hpp: nanobind's keyword matching, defaults taken from a default-constructed object), its
// properties, repr, equality, pickling and copying, and `_fields`, from which omnitraj.scenario reads
// and writes scenario files. A new field is one row.
#pragma once

#include "calls.hpp"
#include "convert.hpp"

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace omnitraj::python {

namespace nb = nanobind;

/// How a field's value looks to Python and in a scenario file: it gives the field's Python type
/// (type_of_kind) and omnitraj.scenario has a reader and a writer per kind.
enum class Kind { number, integer, boolean, limit, state, vector2_or_none, matrix, obstacles, walls, bounds, path, enumeration, segments, heading, numbers };

/// One field of class C: its name, kind and one-line doc; get returns a copy as Python sees it
/// (arrays read-only, lists as tuples), set converts a Python value and names the field in its errors.
template <class C>
struct Field {
  const char* name;
  Kind kind;
  const char* doc;
  nb::object (*get)(const C&);
  void (*set)(C&, nb::handle, const char* field);
  bool required = false;
};

template <class T>
struct is_matrix : std::false_type {};
template <class S, int R, int K, int O, int MR, int MK>
struct is_matrix<Eigen::Matrix<S, R, K, O, MR, MK>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_shared : std::false_type {};
template <class T>
struct is_shared<std::shared_ptr<T>> : std::true_type {};

/// A copy as Python sees it: numbers and enums as themselves, Eigen matrices as read-only numpy
/// arrays (an edit in place would change a copy, so it raises), vectors as tuples.
template <class T>
nb::object to_python(const T& value) {
  if constexpr (is_matrix<T>::value) {
    nb::object array = nb::cast(value, nb::rv_policy::copy);
    array.attr("flags").attr("writeable") = false;
    return array;
  } else if constexpr (is_optional<T>::value || is_shared<T>::value) {
    return value ? to_python(*value) : nb::none();
  } else if constexpr (is_vector<T>::value) {
    nb::list items;
    for (const auto& item : value) items.append(nb::cast(item, nb::rv_policy::copy));
    return nb::tuple(items);
  } else {
    return nb::cast(value, nb::rv_policy::copy);
  }
}

template <class M>
struct member_traits;
template <class C, class T>
struct member_traits<T C::*> {
  using owner = C;
};

/// The row of a field that is the member M, converted by convert(value, field).
template <auto M, auto convert>
constexpr Field<typename member_traits<decltype(M)>::owner> field(const char* name, Kind kind, const char* doc,
                                                                  bool required = false) {
  using C = typename member_traits<decltype(M)>::owner;
  return {name, kind, doc, [](const C& c) { return to_python(c.*M); },
          [](C& c, nb::handle value, const char* f) { c.*M = convert(value, f); }, required};
}

namespace detail {

/// A value as a Python literal: arrays as nested tuples, infinities as None (no limit).
inline nb::object literal(nb::handle value) {
  if (nb::isinstance(value, numpy().attr("ndarray"))) return literal(value.attr("tolist")());
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    nb::list items;
    for (nb::handle item : value) items.append(literal(item));
    return nb::tuple(items);
  }
  if (PyFloat_Check(value.ptr()) && !std::isfinite(PyFloat_AS_DOUBLE(value.ptr()))) return nb::none();
  return nb::borrow(value);
}

/// The Python type of a kind, for signatures and stubs.
inline std::string type_of_kind(Kind kind, nb::handle default_value) {
  switch (kind) {
    case Kind::number: return "float";
    case Kind::integer: return "int";
    case Kind::boolean: return "bool";
    case Kind::limit: return "float | None";
    case Kind::state: return "numpy.typing.ArrayLike";
    case Kind::vector2_or_none:
    case Kind::matrix: return "numpy.typing.ArrayLike | None";
    case Kind::obstacles:
      return "collections.abc.Sequence[Obstacle | numpy.typing.ArrayLike | dict[str, typing.Any]] | numpy.typing.ArrayLike";
    case Kind::walls: return "collections.abc.Sequence[Wall | numpy.typing.ArrayLike | dict[str, float]] | numpy.typing.ArrayLike";
    case Kind::bounds: return "numpy.typing.ArrayLike | None";
    case Kind::path: return "Trajectory | None";
    case Kind::heading: return "Heading | None";
    case Kind::numbers: return "collections.abc.Sequence[float] | numpy.typing.ArrayLike";
    case Kind::segments: return "int | typing.Literal['auto']";
    case Kind::enumeration: {
      const nb::handle type = default_value.type();
      std::string names;
      for (nb::handle member : type.attr("__members__").attr("values")())
        names += (names.empty() ? "'" : ", '") + nb::cast<std::string>(nb::str(member)) + "'";  // named(): without a keyword's '_'

      return nb::cast<std::string>(type.attr("__name__")) + " | typing.Literal[" + names + "]";
    }
  }
  return "object";
}

/// The Python type a getter returns for a kind.
inline std::string returned_type_of_kind(Kind kind, nb::handle default_value) {
  switch (kind) {
    case Kind::number:
    case Kind::limit: return "float";
    case Kind::integer: return "int";
    case Kind::boolean: return "bool";
    case Kind::state:
    case Kind::matrix: return "numpy.typing.NDArray[numpy.float64]";
    case Kind::vector2_or_none: return "numpy.typing.NDArray[numpy.float64] | None";
    case Kind::obstacles: return "tuple[Obstacle, ...]";
    case Kind::walls: return "tuple[Wall, ...]";
    case Kind::bounds: return "numpy.typing.NDArray[numpy.float64] | None";
    case Kind::path: return "Trajectory | None";
    case Kind::heading: return "Heading | None";
    case Kind::numbers: return "tuple[float, ...]";
    case Kind::segments: return "int | typing.Literal['auto']";
    case Kind::enumeration: return nb::cast<std::string>(default_value.type().attr("__name__"));
  }
  return "object";
}

inline const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::number: return "number";
    case Kind::integer: return "integer";
    case Kind::boolean: return "bool";
    case Kind::limit: return "limit";
    case Kind::state: return "state";
    case Kind::vector2_or_none: return "vector2_or_none";
    case Kind::matrix: return "matrix";
    case Kind::obstacles: return "obstacles";
    case Kind::walls: return "walls";
    case Kind::bounds: return "bounds";
    case Kind::path: return "path";
    case Kind::heading: return "heading";
    case Kind::numbers: return "numbers";
    case Kind::enumeration: return "enum";
    case Kind::segments: return "segments";
  }
  return "object";
}

/// The parameters of the constructor: a field's default is its value in a default-constructed C, as
/// a literal; a matrix's is None, which its converter reads as the default.
template <class C, std::size_t N>
std::vector<Parameter> parameters_of(const std::array<Field<C>, N>& table) {
  const C defaults{};
  std::vector<Parameter> out;
  for (const Field<C>& f : table) {
    const nb::object value = f.get(defaults);
    out.push_back({f.name, type_of_kind(f.kind, value),
                   f.required ? nb::object() : f.kind == Kind::matrix ? nb::none() : literal(value)});
  }
  return out;
}

template <class C>
nb::object state_of(nb::handle object) {
  return literal(object.attr("__getstate__")());
}

}  // namespace detail

/// Binds a data class from its table: the constructor (its first `positional` fields may come by
/// position), properties (read-only if frozen), repr with the fields that differ from their
/// defaults, equality, pickling, copy and deepcopy, and `_fields`, a tuple of (name, kind, required,
/// default as a literal, positional) for omnitraj.scenario. finish (may be null) checks a constructed object; aliases are deprecated names.
template <class C, const auto& table>
void def_fields(nb::class_<C>& cls, bool frozen, std::size_t positional = 0, void (*finish)(const C&) = nullptr,
                std::vector<Alias> aliases = {}) {
  constexpr std::size_t count = std::tuple_size_v<std::decay_t<decltype(table)>>;
  def_init<C, count>(
      cls, detail::parameters_of(table), positional,
      [finish](C* self, const std::vector<nb::object>& values) {
        C c;
        for (std::size_t i = 0; i < count; ++i) table[i].set(c, values[i], table[i].name);
        if (finish) finish(c);
        new (self) C(std::move(c));
      },
      aliases);

  const C defaults{};
  static std::deque<std::string> signatures;  // nanobind keeps pointers to them: no reallocation
  for (const Field<C>& f : table) {
    const nb::object value = f.get(defaults);
    signatures.push_back("def " + std::string(f.name) + "(self, /) -> " + detail::returned_type_of_kind(f.kind, value));
    const char* getter = signatures.back().c_str();
    if (frozen) {
      cls.def_prop_ro(f.name, f.get, nb::for_getter(nb::sig(getter)), f.doc);
      continue;
    }
    signatures.push_back("def " + std::string(f.name) + "(self, value: " + detail::type_of_kind(f.kind, value) + ", /) -> None");
    cls.def_prop_rw(f.name, f.get, [set = f.set, name = f.name](C& c, nb::handle value) { set(c, value, name); },
                    nb::for_getter(nb::sig(getter)), nb::for_setter(nb::sig(signatures.back().c_str())),
                    nb::for_setter(nb::arg("value").none()), f.doc);
  }
  for (const Alias& alias : aliases) {
    std::size_t target = 0;
    while (std::string(table[target].name) != alias.new_name) ++target;
    const std::string warning = std::string(alias.old_name) + " is deprecated: use " + alias.new_name;
    const auto warn = [warning] {
      if (PyErr_WarnEx(PyExc_DeprecationWarning, warning.c_str(), 1) != 0) throw nb::python_error();
    };
    cls.def_prop_rw(
        alias.old_name,
        [target, warn](const C& c) {
          warn();
          return table[target].get(c);
        },
        [target, warn](C& c, nb::handle value) {
          warn();
          table[target].set(c, value, table[target].name);
        },
        nb::for_setter(nb::arg("value").none()), "Deprecated name of the field named in the warning.");
  }

  nb::list names;
  for (std::size_t i = 0; i < count; ++i)
    names.append(nb::make_tuple(table[i].name, detail::kind_name(table[i].kind), table[i].required,
                                detail::literal(table[i].get(defaults)), i < positional));
  cls.attr("_fields") = nb::tuple(names);
  cls.def("__repr__", [](const C& c) {
    const C defaults{};
    std::string out = nb::cast<std::string>(nb::type<C>().attr("__name__")) + "(";
    bool first = true;
    for (const Field<C>& f : table) {
      const nb::object value = detail::literal(f.get(c));
      if (!f.required && value.equal(detail::literal(f.get(defaults)))) continue;
      out += (first ? "" : ", ") + std::string(f.name) + "=" + nb::cast<std::string>(nb::repr(value));
      first = false;
    }
    return out + ")";
  });
  cls.def("__getstate__", [](const C& c) {
    nb::list state;
    for (const Field<C>& f : table) state.append(f.get(c));
    return nb::tuple(state);
  });
  cls.def("__setstate__", [](C& c, const nb::tuple& state) {
    new (&c) C();
    for (std::size_t i = 0; i < count; ++i) table[i].set(c, state[i], table[i].name);
  });
  // Equal when every field is (arrays by value); only a frozen class, which cannot change, hashes.
  cls.def("__eq__", [](nb::handle self, nb::handle other) {
    return nb::isinstance<C>(other) && detail::state_of<C>(self).equal(detail::state_of<C>(other));
  }, nb::arg("other").none());
  if (frozen)
    cls.def("__hash__", [](nb::handle self) { return nb::hash(detail::state_of<C>(self)); });
  else
    cls.attr("__hash__") = nb::none();
  cls.def("__copy__", [](const C& c) { return C(c); });
  cls.def("__deepcopy__", [](const C& c, nb::handle) { return C(c); }, nb::arg("memo"));
}

/// The read-only fields of a result class, bound as properties and pickled from the same list;
/// copy and deepcopy use the C++ copy.
template <class C>
class ReadOnlyFields {
 public:
  explicit ReadOnlyFields(nb::class_<C>& cls) : cls_(cls) {}

  template <class T>
  ReadOnlyFields& field(const char* name, T C::*member, const char* doc) {
    cls_.def_ro(name, member, doc);
    members_->push_back({[member](const C& c) { return nb::cast(c.*member, nb::rv_policy::copy); },
                         [member](C& c, nb::handle value) { c.*member = nb::cast<T>(value); }});
    return *this;
  }

  /// Ends the list: defines __getstate__, __setstate__, __copy__ and __deepcopy__.
  void pickle() {
    cls_.def("__getstate__", [members = members_](const C& c) {
      nb::list state;
      for (const Member& m : *members) state.append(m.get(c));
      return nb::tuple(state);
    });
    cls_.def("__setstate__", [members = members_](C& c, const nb::tuple& state) {
      new (&c) C();
      for (std::size_t i = 0; i < members->size(); ++i) (*members)[i].set(c, state[i]);
    });
    cls_.def("__copy__", [](const C& c) { return C(c); });
    cls_.def("__deepcopy__", [](const C& c, nb::handle) { return C(c); }, nb::arg("memo"));
  }

 private:
  struct Member {
    std::function<nb::object(const C&)> get;
    std::function<void(C&, nb::handle)> set;
  };
  nb::class_<C>& cls_;
  std::shared_ptr<std::vector<Member>> members_ = std::make_shared<std::vector<Member>>();
};

}  // namespace omnitraj::python

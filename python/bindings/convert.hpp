// Python values to the library's types. Every error names the field in the library's own form,
// "field: reason": a TypeError for a wrong type, a ValueError (InvalidInput) for a wrong shape or
// size. Values themselves (finite, positive, ...) are the library's validate() to judge.
#pragma once

#include <omnitraj/omnitraj.hpp>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace omnitraj::python {

namespace nb = nanobind;

[[noreturn]] inline void type_error(const std::string& field, const std::string& reason) {
  throw nb::type_error((field + ": " + reason).c_str());
}

/// The type of a value as a user would name it: "str", "None", "numpy.ndarray", "omnitraj.Problem".
inline std::string type_of(nb::handle value) {
  if (value.is_none()) return "None";
  const std::string module = nb::cast<std::string>(value.type().attr("__module__"));
  const std::string name = nb::cast<std::string>(value.type().attr("__qualname__"));
  if (module == "builtins") return name;
  return (module.rfind("omnitraj.", 0) == 0 ? "omnitraj" : module) + "." + name;
}

inline nb::module_ numpy() { return nb::module_::import_("numpy"); }

// Python's bool and numpy's: both have __index__, yet True is no degree and no tolerance.
inline bool is_bool(nb::handle value) {
  return PyBool_Check(value.ptr()) || nb::isinstance(value, numpy().attr("bool_"));
}

// "1 value", "3 values".
inline std::string how_many(std::size_t n) { return std::to_string(n) + (n == 1 ? " value" : " values"); }

inline bool is_str(nb::handle value) { return PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()); }

inline std::vector<std::size_t> shape(nb::handle array) {
  return nb::cast<std::vector<std::size_t>>(array.attr("shape"));
}

inline std::size_t ndim(nb::handle array) { return shape(array).size(); }

inline std::string shape_of(nb::handle array) { return nb::repr(array.attr("shape")).c_str(); }

/// value as a float64 numpy array, as numpy.asarray(value, dtype=float) makes it, but only from
/// real numbers (bool, int, float): strings and complex numbers, which numpy would parse or
/// truncate, are a TypeError that says what `expected` was.
inline nb::object real_array(nb::handle value, const std::string& field, const std::string& expected) {
  nb::object array;
  try {
    array = numpy().attr("asarray")(value);
  } catch (nb::python_error& e) {
    if (e.matches(PyExc_ValueError)) throw InvalidInput(field, "expected " + expected + ", got a ragged sequence");
    if (!e.matches(PyExc_TypeError)) throw;
    type_error(field, "expected " + expected + ", got " + type_of(value));
  }
  const std::string kind = nb::cast<std::string>(array.attr("dtype").attr("kind"));
  if (kind.find_first_of("biuf") == std::string::npos) {
    std::string got = type_of(value);
    if (nb::isinstance(value, numpy().attr("ndarray")))
      got = "an array of " + nb::cast<std::string>(array.attr("dtype").attr("name"));
    else if (ndim(array) > 0)
      got += kind == "c" ? " with complex numbers" : kind == "U" || kind == "S" ? " with strings" : " with non-numbers";
    type_error(field, "expected " + expected + ", got " + got);
  }
  return numpy().attr("asarray")(array, nb::arg("dtype") = "float64");
}

/// A real number: int, float or a numpy scalar or 0-d array of them; not bool.
inline double to_float(nb::handle value, const std::string& field) {
  if (PyFloat_Check(value.ptr())) return PyFloat_AS_DOUBLE(value.ptr());
  if (PyLong_Check(value.ptr()) && !PyBool_Check(value.ptr())) {
    const double result = PyLong_AsDouble(value.ptr());
    if (result == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw InvalidInput(field, "too large for a float");
    }
    return result;
  }
  if (is_bool(value) || is_str(value)) type_error(field, "expected a float, got " + type_of(value));
  const nb::object array = real_array(value, field, "a float");
  if (ndim(array) != 0) type_error(field, "expected a float, got an array of shape " + shape_of(array));
  return nb::cast<double>(array.attr("item")());
}

/// A limit [unit of the field]: a float, or None for no limit.
inline double to_limit(nb::handle value, const std::string& field) {
  return value.is_none() ? no_limit : to_float(value, field);
}

/// An int that fits in a C int: Python's or numpy's, not bool and not a float, even 5.0.
inline int to_int(nb::handle value, const std::string& field) {
  if (is_bool(value) || !PyIndex_Check(value.ptr())) type_error(field, "expected an int, got " + type_of(value));
  const nb::object index = nb::steal(PyNumber_Index(value.ptr()));
  if (!index.is_valid()) {  // a float array, whose __index__ refuses
    PyErr_Clear();
    type_error(field, "expected an int, got " + type_of(value));
  }
  int overflow = 0;
  const long long result = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || result < INT_MIN || result > INT_MAX)
    throw InvalidInput(field, std::string(nb::repr(index).c_str()) + " is out of range of a 32-bit int");
  return static_cast<int>(result);
}

/// True or False, Python's or numpy's; not 0, 1 or a string.
inline bool to_bool(nb::handle value, const std::string& field) {
  if (!is_bool(value)) type_error(field, "expected a bool, got " + type_of(value));
  return PyObject_IsTrue(value.ptr()) == 1;
}

/// A member of the bound enum E, or its name as a str ("dense"); not an int.
template <class E>
E to_enum(nb::handle value, const std::string& field) {
  const nb::object type = nb::borrow(nb::type<E>());
  const std::string name = nb::cast<std::string>(type.attr("__name__"));
  E result{};
  if (PyUnicode_Check(value.ptr())) {
    const nb::object members = type.attr("__members__");
    // A member named for a Python keyword carries an underscore: Search.global_ for 'global'.
    const auto contains = [&](nb::handle key) { return PySequence_Contains(members.ptr(), key.ptr()) == 1; };
    if (const nb::str keyword((nb::cast<std::string>(value) + "_").c_str()); contains(keyword))
      return nb::cast<E>(members[keyword]);
    if (!contains(value)) {
      std::string known;
      for (nb::handle key : members) {
        std::string name = nb::cast<std::string>(key);
        if (name.back() == '_') name.pop_back();
        known += (known.empty() ? "'" : ", '") + name + "'";
      }
      throw InvalidInput(field, "must be one of " + known + " (got '" + nb::cast<std::string>(value) + "')");
    }
    return nb::cast<E>(members[value]);
  }
  if (!nb::try_cast<E>(value, result, false))
    type_error(field, "expected an omnitraj." + name + " or its name, got " + type_of(value));
  return result;
}

/// The instance of the bound class T that value is, not a copy.
template <class T>
T& to_instance(nb::handle value, const std::string& field) {
  if (!nb::isinstance<T>(value))
    type_error(field, "expected an omnitraj." + nb::cast<std::string>(nb::type<T>().attr("__name__")) + ", got " +
                          type_of(value));
  return nb::cast<T&>(value);
}

/// A 1-D array of floats of any length; `expected` says what it stands for in type errors.
inline Eigen::VectorXd to_vector(nb::handle value, const std::string& field, const std::string& expected) {
  const nb::object array = real_array(value, field, expected);
  if (ndim(array) == 0) type_error(field, "expected " + expected + ", got " + type_of(value));
  if (ndim(array) != 1) throw InvalidInput(field, "expected a 1-D array, got shape " + shape_of(array));
  return nb::cast<Eigen::VectorXd>(array);
}

inline Eigen::VectorXd to_vector(nb::handle value, const std::string& field) {
  return to_vector(value, field, "a 1-D array of floats");
}

/// (x, y, vx, vy) [m, m/s], or (x, y) for a state at rest.
inline Eigen::Vector4d to_state(nb::handle value, const std::string& field) {
  const Eigen::VectorXd values = to_vector(value, field, "(x, y, vx, vy) or (x, y) as floats");
  if (values.size() != 2 && values.size() != 4)
    throw InvalidInput(field, "expected (x, y, vx, vy) or (x, y), got " + how_many(values.size()));
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  state.head(values.size()) = values;
  return state;
}

/// An n x n array of floats (nested lists too).
template <int n>
Eigen::Matrix<double, n, n> to_square(nb::handle value, const std::string& field) {
  const std::string size = std::to_string(n);
  const nb::object array = real_array(value, field, "a " + size + "x" + size + " array of floats");
  if (ndim(array) == 0)
    type_error(field, "expected a " + size + "x" + size + " array of floats, got " + type_of(value));
  if (shape(array) != std::vector<std::size_t>{std::size_t{n}, std::size_t{n}})
    throw InvalidInput(field, "expected shape (" + size + ", " + size + "), got " + shape_of(array));
  return nb::cast<Eigen::Matrix<double, n, n>>(array);
}

/// The result of calling a bound type with keyword arguments, its errors prefixed by `field`:
/// Obstacle(**{"x": 1, "radius": "r"}) for obstacles[2] raises "obstacles[2].radius: ...".
template <class T>
T construct_from_dict(nb::handle dict, const std::string& field) {
  try {
    return nb::cast<T>(nb::borrow(nb::type<T>())(**nb::borrow<nb::dict>(dict)));
  } catch (nb::python_error& e) {
    const bool type = e.matches(PyExc_TypeError);
    if (!type && !e.matches(PyExc_ValueError)) throw;
    const std::string message = nb::cast<std::string>(nb::str(e.value()));
    if (type) type_error(field + "." + message.substr(0, message.find(':')), message.substr(message.find(':') + 2));
    throw InvalidInput(field + "." + message.substr(0, message.find(':')), message.substr(message.find(':') + 2));
  }
}

// An enum whose members print and compare as their names: str(Status.solved) == "solved" and
// Status.solved == "solved" (a member named for a Python keyword, like Search.global_, without its
// underscore). Enum's own hash is that of the name, so equality and hashing agree.
template <class E>
void named(nb::enum_<E>& e) {
  const auto name = [](nb::handle member) {
    std::string text = nb::cast<std::string>(member.attr("name"));
    if (text.back() == '_') text.pop_back();
    return text;
  };
  e.def("__str__", [name](nb::handle self) { return name(self); });
  e.def("__eq__", [name](nb::handle self, nb::handle other) {
    return PyUnicode_Check(other.ptr()) ? name(self) == nb::cast<std::string>(other) : self.is(other);
  }, nb::arg("other").none());
}

/// (x, y) as floats, or None for none (a boundary acceleration that is left free).
inline std::optional<Eigen::Vector2d> to_vector2_or_none(nb::handle value, const std::string& field) {
  if (value.is_none()) return std::nullopt;
  const Eigen::VectorXd values = to_vector(value, field, "(x, y) as floats or None");
  if (values.size() != 2) throw InvalidInput(field, "expected (x, y), got " + how_many(values.size()));
  return Eigen::Vector2d(values);
}

/// A weight matrix (to_square), or None for the identity, the paper's weights (eq. 8).
template <int n>
Eigen::Matrix<double, n, n> to_weight(nb::handle value, const std::string& field) {
  return value.is_none() ? Eigen::Matrix<double, n, n>::Identity() : to_square<n>(value, field);
}

/// Items of a bound value type T from a list of T, of rows of numbers (of one of `lengths`) or of
/// dicts of T's fields, mixed as it may be, or an (m, length) array; from_row makes a T of a row.
template <class T, class FromRow>
std::vector<T> to_items(nb::handle value, const std::string& field, const std::vector<Eigen::Index>& lengths,
                        const std::string& row, FromRow from_row) {
  const std::string name = nb::cast<std::string>(nb::type<T>().attr("__name__"));
  std::string counts;
  for (Eigen::Index n : lengths) counts += (counts.empty() ? "" : " or ") + std::to_string(n);
  const auto make = [&](const Eigen::VectorXd& v, const std::string& item) {
    if (std::find(lengths.begin(), lengths.end(), v.size()) == lengths.end())
      throw InvalidInput(item, "expected " + row + " (" + counts + " values), got " + how_many(v.size()));
    return from_row(v);
  };
  std::vector<T> items;
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    for (std::size_t i = 0; i < nb::len(value); ++i) {
      const nb::object entry = value[i];
      const std::string item = field + "[" + std::to_string(i) + "]";
      if (nb::isinstance<T>(entry)) items.push_back(nb::cast<T>(entry));
      else if (PyDict_Check(entry.ptr())) items.push_back(construct_from_dict<T>(entry, item));
      else items.push_back(make(to_vector(entry, item, row + " as floats, a dict or an omnitraj." + name), item));
    }
    return items;
  }
  const std::string expected = "a list of " + row + " or an (m, " + counts + ") array";
  const nb::object array = real_array(value, field, expected);
  if (ndim(array) == 0) type_error(field, "expected " + expected + ", got " + type_of(value));
  const std::vector<std::size_t> dims = shape(array);
  if (dims.size() != 2 || std::find(lengths.begin(), lengths.end(), static_cast<Eigen::Index>(dims[1])) == lengths.end())
    throw InvalidInput(field, "expected shape (m, " + counts + "), got " + shape_of(array));
  const auto rows = nb::cast<Eigen::MatrixXd>(array);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) items.push_back(from_row(Eigen::VectorXd(rows.row(i).transpose())));
  return items;
}

/// Obstacles: Obstacle items (Obstacle.following(...) among them), (x, y, radius) or (x, y,
/// radius, vx, vy) [m, m/s], dicts, or an (m, 3) or (m, 5) array.
inline std::vector<Obstacle> to_obstacles(nb::handle value, const std::string& field) {
  return to_items<Obstacle>(value, field, {3, 5}, "(x, y, radius[, vx, vy])", [](const Eigen::VectorXd& v) {
    Obstacle o{v(0), v(1), v(2)};
    if (v.size() == 5) {
      o.vx = v(3);
      o.vy = v(4);
    }
    return o;
  });
}

/// Walls: Wall items, (x1, y1, x2, y2, clearance) [m], dicts, or an (m, 5) array.
inline std::vector<Wall> to_walls(nb::handle value, const std::string& field) {
  return to_items<Wall>(value, field, {5}, "(x1, y1, x2, y2, clearance)",
                        [](const Eigen::VectorXd& v) { return Wall{v(0), v(1), v(2), v(3), v(4)}; });
}

/// (xmin, ymin, xmax, ymax) [m], or None or an empty sequence for no bounds.
inline std::optional<Eigen::Vector4d> to_bounds(nb::handle value, const std::string& field) {
  if (value.is_none()) return std::nullopt;
  const Eigen::VectorXd v = to_vector(value, field, "(xmin, ymin, xmax, ymax) as floats or None");
  if (v.size() == 0) return std::nullopt;
  if (v.size() != 4) throw InvalidInput(field, "expected (xmin, ymin, xmax, ymax), got " + how_many(v.size()));
  return Eigen::Vector4d(v);
}

/// Problem.segments: 'auto' (Problem::automatic_segments, the route chooses) or a count >= 1.
inline int to_segments(nb::handle value, const std::string& field) {
  if (PyUnicode_Check(value.ptr())) {
    const std::string text = nb::cast<std::string>(value);
    if (text != "auto") throw InvalidInput(field, "must be 'auto' or an int >= 1, got '" + text + "'");
    return Problem::automatic_segments;
  }
  if (is_bool(value) || !PyIndex_Check(value.ptr())) type_error(field, "expected 'auto' or an int, got " + type_of(value));
  const int count = to_int(value, field);
  if (count < 1) throw InvalidInput(field, "must be 'auto' or an int >= 1, got " + std::to_string(count));
  return count;
}

/// A Trajectory (a copy, shared by the obstacles made from it), or None.
inline std::shared_ptr<const Trajectory> to_path(nb::handle value, const std::string& field) {
  if (value.is_none()) return nullptr;
  return std::make_shared<const Trajectory>(to_instance<Trajectory>(value, field));
}

/// Floats of any number (a 1-D array, a sequence; empty too).
inline std::vector<double> to_numbers(nb::handle value, const std::string& field) {
  const Eigen::VectorXd v = to_vector(value, field, "a sequence of floats");
  return std::vector<double>(v.data(), v.data() + v.size());
}

inline std::optional<Heading> to_heading(nb::handle value, const std::string& field) {
  if (value.is_none()) return std::nullopt;
  return to_instance<Heading>(value, field);
}

}  // namespace omnitraj::python

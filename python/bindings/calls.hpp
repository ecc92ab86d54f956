// Calls with nanobind's own keyword matching and errors that name the argument. Every parameter is
// declared to nanobind, so keywords are matched by it, with a sentinel default that tells given
// from left out; what nanobind cannot match lands in *args and **kwargs, which resolve() turns into
// "name: reason" TypeErrors (and deprecated aliases into their new names). The signature nanobind
// shows, and the stubs list, is the call's own: parameters, types and defaults, without the sentinels.
#pragma once

#include "convert.hpp"

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace omnitraj::python {

namespace nb = nanobind;

/// A parameter: its name, its Python type (for the signature) and its default (an invalid
/// object for a required one).
struct Parameter {
  std::string name;
  std::string type;
  nb::object default_value;
};

/// A deprecated keyword and the parameter it became; still accepted for one release, with a DeprecationWarning.
struct Alias {
  const char* old_name;
  const char* new_name;
};

namespace detail {

/// Marks an argument left out. Never released: a static nb::object would be destroyed after the
/// interpreter at exit.
inline nb::handle missing() {
  static const nb::handle sentinel = nb::module_::import_("builtins").attr("object")().release();
  return sentinel;
}

/// repr() of a default for a signature: enums qualified by the module as imported, which stubgen strips.
inline std::string default_text(nb::handle value) {
  if (nb::hasattr(value.type(), "__members__"))
    return nb::cast<std::string>(value.type().attr("__module__")) + "." +
           nb::cast<std::string>(value.type().attr("__name__")) + "." + nb::cast<std::string>(value.attr("name"));
  return nb::cast<std::string>(nb::repr(value));
}

}  // namespace detail

/// "def name(self, a: A, b: B = 1, *, c: C = None) -> R": the first `positional` parameters may
/// come by position, the rest by keyword only.
inline std::string signature(const std::string& name, bool method, const std::vector<Parameter>& parameters,
                             std::size_t positional, const std::string& returns) {
  std::string out = "def " + name + "(" + (method ? "self" : "");
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0 || method) out += ", ";
    if (i == positional) out += "*, ";
    const Parameter& p = parameters[i];
    out += p.name + ": " + p.type;
    if (p.default_value.is_valid()) out += " = " + detail::default_text(p.default_value);
  }
  return out + ") -> " + returns;
}

/// The arguments of a call in the order of `parameters`: the first `positional` may come by
/// position; an alias stands for its new name; left-out ones take their defaults. Raises TypeError
/// "name: reason" for too many positional arguments, one given twice, an unknown keyword or a
/// missing required one.
inline std::vector<nb::object> resolve(const std::string& function, const std::vector<Parameter>& parameters,
                                       std::size_t positional, const nb::args& args, const nb::kwargs& kwargs,
                                       const nb::handle* given, const std::vector<Alias>& aliases = {}) {
  std::vector<nb::object> values;
  for (std::size_t i = 0; i < parameters.size(); ++i) values.push_back(nb::borrow(given[i]));
  const auto put = [&](std::size_t i, nb::handle value) {
    if (!values[i].is(detail::missing())) type_error(parameters[i].name, "given twice");
    values[i] = nb::borrow(value);
  };
  const std::string takes = function + "() takes " + (positional ? std::to_string(positional) : std::string("no")) +
                            " positional arguments, got " + std::to_string(args.size());
  if (args.size() > positional && positional < parameters.size())
    type_error(parameters[positional].name, "must be given by keyword: " + takes);
  if (args.size() > positional) type_error(function, "too many arguments: " + takes);
  for (std::size_t i = 0; i < args.size(); ++i) put(i, args[i]);
  for (const auto& [key, value] : kwargs) {
    const std::string name = nb::cast<std::string>(key);
    std::size_t target = parameters.size();
    for (const Alias& alias : aliases)
      for (std::size_t i = 0; name == alias.old_name && i < parameters.size(); ++i)
        if (parameters[i].name == alias.new_name) target = i;
    if (target == parameters.size()) {
      std::string names;
      for (const Parameter& p : parameters) names += (names.empty() ? "" : ", ") + p.name;
      type_error(name, "unexpected keyword argument of " + function + "(); it takes " + names);
    }
    const std::string warning = function + "(" + name + "=...) is deprecated: use " + parameters[target].name;
    if (PyErr_WarnEx(PyExc_DeprecationWarning, warning.c_str(), 2) != 0) throw nb::python_error();
    put(target, value);
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!values[i].is(detail::missing())) continue;
    if (!parameters[i].default_value.is_valid())
      type_error(parameters[i].name, "missing, a required argument of " + function + "()");
    values[i] = parameters[i].default_value;
  }
  return values;
}

namespace detail {

template <std::size_t... I, class Body>
auto function_entry(std::index_sequence<I...>, Body body) {
  return [body](nb::args args, decltype((void)I, nb::handle())... given, nb::kwargs kwargs) {
    const nb::handle values[] = {given...};
    return body(args, kwargs, values);
  };
}

template <class C, std::size_t... I, class Body>
auto init_entry(std::index_sequence<I...>, Body body) {
  return [body](C* self, nb::args args, decltype((void)I, nb::handle())... given, nb::kwargs kwargs) {
    const nb::handle values[] = {given...};
    body(self, args, kwargs, values);
  };
}

template <class C, std::size_t... I, class Body>
auto method_entry(std::index_sequence<I...>, Body body) {
  return [body](C& self, nb::args args, decltype((void)I, nb::handle())... given, nb::kwargs kwargs) {
    const nb::handle values[] = {given...};
    return body(self, args, kwargs, values);
  };
}

template <class Target, class Entry, std::size_t... I, class... Extra>
void def_entry(Target& target, const char* name, Entry&& entry, std::index_sequence<I...>,
               const std::vector<Parameter>& parameters, const Extra&... extra) {
  target.def(name, std::forward<Entry>(entry), nb::arg("args"), nb::kw_only(),
             (nb::arg(parameters[I].name.c_str()).none() = nb::borrow(missing()))..., nb::arg("kwargs"), extra...);
}

}  // namespace detail

/// Defines module function `name` of N parameters; body(values) receives resolve()'s values.
// The parameters belong to the function: nanobind copies the names and the signature, and the
// defaults, Python objects, go with the function while the interpreter lives. (Held past its end,
// an enum member default would keep its type alive, which nanobind reports as a leak at exit.)
template <std::size_t N, class Body>
void def_function(nb::module_& m, const char* name, std::vector<Parameter> parameters, std::size_t positional,
                  const std::string& returns, const char* doc, Body body, std::vector<Alias> aliases = {}) {
  const auto kept = std::make_shared<const std::vector<Parameter>>(std::move(parameters));
  const auto entry = detail::function_entry(std::make_index_sequence<N>{},
                                            [=](const nb::args& args, const nb::kwargs& kwargs, const nb::handle* given) {
                                              return body(resolve(name, *kept, positional, args, kwargs, given, aliases));
                                            });
  detail::def_entry(m, name, entry, std::make_index_sequence<N>{}, *kept,
                    nb::sig(signature(name, false, *kept, positional, returns).c_str()), doc);
}

/// Defines the constructor of C from N parameters; build(self, values) constructs *self in place.
template <class C, std::size_t N, class Build>
void def_init(nb::class_<C>& cls, std::vector<Parameter> parameters, std::size_t positional, Build build,
              std::vector<Alias> aliases = {}) {
  const auto kept = std::make_shared<const std::vector<Parameter>>(std::move(parameters));  // as in def_function
  const std::string function = nb::cast<std::string>(cls.attr("__name__"));
  const auto entry = detail::init_entry<C>(
      std::make_index_sequence<N>{}, [=](C* self, const nb::args& args, const nb::kwargs& kwargs, const nb::handle* given) {
        build(self, resolve(function, *kept, positional, args, kwargs, given, aliases));
      });
  detail::def_entry(cls, "__init__", entry, std::make_index_sequence<N>{}, *kept,
                    nb::sig(signature("__init__", true, *kept, positional, "None").c_str()));
}

/// Defines method `name` of C from N parameters; body(self, values) receives resolve()'s values.
template <class C, std::size_t N, class Body>
void def_method(nb::class_<C>& cls, const char* name, std::vector<Parameter> parameters, std::size_t positional,
                const std::string& returns, const char* doc, Body body) {
  const auto kept = std::make_shared<const std::vector<Parameter>>(std::move(parameters));  // as in def_function
  const std::string function = nb::cast<std::string>(cls.attr("__name__")) + "." + name;
  const auto entry = detail::method_entry<C>(
      std::make_index_sequence<N>{}, [=](C& self, const nb::args& args, const nb::kwargs& kwargs, const nb::handle* given) {
        return body(self, resolve(function, *kept, positional, args, kwargs, given));
      });
  detail::def_entry(cls, name, entry, std::make_index_sequence<N>{}, *kept,
                    nb::sig(signature(name, true, *kept, positional, returns).c_str()), doc);
}

}  // namespace omnitraj::python
